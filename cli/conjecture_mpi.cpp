// The conjecture sweep under mpirun (docs/conjecture.md, "Beyond one
// machine").  Rank 0 prepares the journal and tells every rank what is
// left; the sequences are dealt out by rank (a static deal, so that a
// resumed run deals the rest the same way whatever finished); each rank
// computes its sequences in its own process, journals each record and
// sends a progress message to rank 0; at the end every rank sends its
// records to rank 0, which writes the outputs with the same code as a run
// on one machine.  Built only with -DASCAT_MPI=ON (the default).
#include "cli/conjecture_sweep.hpp"

#include "cli/commands.hpp"
#include "cli/game_options.hpp"
#include "geometry/errors.hpp"

#include <cstdlib>
#include <iostream>

#ifdef ASCAT_WITH_MPI
#include <boost/mpi/collectives.hpp>
#include <boost/mpi/communicator.hpp>
#include <boost/mpi/environment.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>
#endif

namespace ascat::cli {

bool launched_by_mpirun() {
  // Open MPI's launcher sets the first; PMI-based launchers (MPICH, Slurm)
  // the second.
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr;
}

#ifdef ASCAT_WITH_MPI

namespace {

namespace mpi = boost::mpi;

constexpr int kTagProgress = 1;  ///< a record's class, after each sequence
constexpr int kTagRecords = 2;   ///< a rank's records, once, at its end

/// What rank 0 tells every rank before the work: an error (every rank
/// stops with it), or the definition and the sequences left.
struct Plan {
  std::string error;
  std::string definition;  ///< sweep.json's text
  std::vector<std::size_t> pending;
};

Plan prepare(const SweepJournal& journal, const std::optional<SweepDefinition>& fresh, SweepRecords& done) {
  Plan p;
  try {
    const SweepDefinition d = open_sweep(journal, fresh, done);
    p.pending = pending_sequences(d, done);
    p.definition = sweep_definition_json(d).dump();
  } catch (const InputError& e) {
    p.error = e.what();
  }
  return p;
}

/// Rank 0's bookkeeping of the other ranks' messages.
struct Collector {
  SweepProgress& progress;
  SweepRecords& records;
  bool interrupted = false;
  int ranks_done = 0;

  void receive(mpi::communicator& world, const mpi::status& s) {
    std::string text;
    world.recv(s.source(), s.tag(), text);
    const Json j = parse_json(text, "the message of rank " + std::to_string(s.source()));
    if (s.tag() == kTagProgress) {
      progress.add(j);
      return;
    }
    for (const Json& r : j.at("records")) records[r.at("id").get<std::size_t>()] = r;
    interrupted = interrupted || j.at("interrupted").get<bool>();
    ++ranks_done;
  }
};

}  // namespace

int run_sweep_mpi(const SweepJournal& journal, const std::optional<SweepDefinition>& fresh, bool quiet) {
  mpi::environment env;
  mpi::communicator world;
  const int rank = world.rank(), size = world.size();
  SweepRecords done;
  Plan plan;
  if (rank == 0) plan = prepare(journal, fresh, done);
  mpi::broadcast(world, plan.error, 0);
  if (!plan.error.empty()) throw InputError(plan.error);
  mpi::broadcast(world, plan.definition, 0);
  mpi::broadcast(world, plan.pending, 0);
  const SweepDefinition d = sweep_definition_from_json(parse_json(plan.definition, "the sweep definition"), "rank 0");
  SweepProgress progress(d, done, quiet || rank != 0);
  Collector collector{progress, done};
  if (rank == 0 && !quiet) {
    std::cerr << "conjecture: " << plan.pending.size() << " of " << d.sequences.size() << " sequences to run on " << size
              << " MPI ranks, in '" << journal.directory() << "'\n";
  }

  Json mine = Json::array();
  bool interrupted = false, unsaved = false;
  {
    const SigintScope sigint;
    for (std::size_t k = static_cast<std::size_t>(rank); k < plan.pending.size(); k += static_cast<std::size_t>(size)) {
      const std::size_t id = plan.pending[k];
      const SweepItemResult r = run_sweep_item(d.sequences[id].spec, d.bounds, SigintScope::flag());
      if (r.interrupted) {
        interrupted = true;
        break;
      }
      Json record = sweep_record(id, d.sequences[id], sweep_item_json(r, d.bounds, true));
      try {
        journal.save(id, record);
      } catch (const InputError& e) {
        // A rank on a machine that does not share the directory cannot
        // journal: its records still reach rank 0, only --resume would run
        // them again.
        if (!unsaved) std::cerr << "ascat conjecture: rank " << rank << ": " << e.what() << " (not journalled)\n";
        unsaved = true;
      }
      if (rank == 0) {
        progress.add(record);
        done[id] = std::move(record);
        while (const boost::optional<mpi::status> s = world.iprobe(mpi::any_source, kTagProgress)) collector.receive(world, *s);
        progress.show(0);
      } else {
        world.send(0, kTagProgress, Json{{"class", record.at("class")}}.dump());
        mine.push_back(std::move(record));
      }
    }
  }
  if (rank != 0) {
    world.send(0, kTagRecords, Json{{"interrupted", interrupted}, {"records", std::move(mine)}}.dump());
    return interrupted ? kExitInterrupted : 0;
  }
  collector.interrupted = interrupted;
  while (collector.ranks_done < size - 1) {
    collector.receive(world, world.probe(mpi::any_source, mpi::any_tag));
    progress.show(0);
  }
  progress.show(0, true);
  return finish_sweep(journal, d, done, collector.interrupted || done.size() < d.sequences.size());
}

#else

int run_sweep_mpi(const SweepJournal&, const std::optional<SweepDefinition>&, bool) {
  throw InputError("this ascat was built without MPI (-DASCAT_MPI=OFF): run the sweep with --jobs on one machine, "
                   "or rebuild with -DASCAT_MPI=ON");
}

#endif

}  // namespace ascat::cli
