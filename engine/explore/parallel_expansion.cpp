#include "engine/explore/parallel_expansion.hpp"

#include "engine/io/monitor.hpp"

#include <algorithm>
#include <new>

namespace ascat {

namespace {

// States are handed out in chunks: small enough that the threads finish a
// batch together, large enough that the shared counter is rarely touched.
constexpr StateId kChunk = 16;

}  // namespace

std::size_t hardware_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

std::uint32_t ParallelExpander::Worker::local_value(const Rational& v) {
  // Few distinct values exist; looked up before inserting so that a value
  // met again is not copied.
  if (const auto it = value_ids.find(v); it != value_ids.end()) return it->second;
  const auto id = static_cast<std::uint32_t>(values.size());
  value_ids.emplace(v, id);
  values.push_back(v);
  global_value.push_back(kNoValue);
  return id;
}

ParallelExpander::ParallelExpander(const NextStateGenerator& g, std::size_t robots, std::size_t threads)
    : generator_(g), robots_(robots) {
  for (std::size_t i = 0; i < threads; ++i) workers_.push_back(std::make_unique<Worker>());
  stops_.resize(threads);
  errors_.resize(threads);
  // The caller's thread is worker 0; the others wait for batches.
  for (std::size_t i = 1; i < threads; ++i) threads_.emplace_back([this, i] { thread_main(i); });
}

ParallelExpander::~ParallelExpander() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void ParallelExpander::thread_main(std::size_t w) {
  std::size_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return quit_ || generation_ != seen; });
      if (quit_) return;
      seen = generation_;
    }
    run_worker(w);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      --running_;
    }
    done_.notify_one();
  }
}

void ParallelExpander::run_worker(std::size_t w) {
  Worker& wk = *workers_[w];
  // The monitor's poll, check and admit read atomics only, so every worker
  // polls it directly: a limit is seen by each within its next poll.
  const StopScope scope(monitor_);
  try {
    while (!abort_.load(std::memory_order_relaxed)) {
      // Chunks are taken in increasing order, so each worker meets its
      // states in id order: an encoding a worker creates first in state s
      // does not occur in any state before s of the batch (see resolve in
      // the explorer).
      const StateId begin = next_.fetch_add(kChunk, std::memory_order_relaxed);
      if (begin >= last_) break;
      const StateId end = std::min<StateId>(begin + kChunk, last_);
      for (StateId s = begin; s < end && !abort_.load(std::memory_order_relaxed); ++s) expand_one(wk, w, s);
    }
  } catch (const LimitReached& e) {
    stops_[w] = e.reason();
    abort_.store(true);
  } catch (const std::bad_alloc&) {
    stops_[w] = StopReason::memory_limit;
    abort_.store(true);
  } catch (...) {
    errors_[w] = std::current_exception();
    abort_.store(true);
  }
}

void ParallelExpander::expand_one(Worker& wk, std::size_t w, StateId s) {
  BatchState& st = states_[s - first_];
  st.worker = static_cast<std::uint32_t>(w);
  st.action_begin = wk.actions.size();
  st.created_begin = wk.created.size();
  const std::size_t integer_before = wk.work.integer_states, fallbacks_before = wk.work.exact_fallbacks;
  IntegerConfiguration& scratch = wk.work_scratch;
  const IdOf id_of = [&](const std::string& e) -> std::optional<StateId> {
    poll_stop();
    if (const auto id = store_->find(e)) return id;
    const auto [local, inserted] = wk.created.insert(e);
    if (inserted) wk.created_collision.push_back(encoded_collision(e, robots_, scratch));
    return kProvisional | local;
  };
  const Configuration* parent = nullptr;
  Configuration exact_parent;
  const bool with_goal = goal_ != nullptr && *goal_;
  generator_.expand(store_->encoding(s), robots_, id_of, with_goal, wk.work, [&](const ActionRecord& a) {
    BatchAction b;
    b.robot = static_cast<std::uint16_t>(a.robot);
    b.compute = a.compute;
    b.truncated = a.truncated;
    b.escape = a.truncated;
    b.outcomes = static_cast<std::uint32_t>(a.count);
    b.target_begin = wk.targets.size();
    // The escaping mass exactly as the sequential search computes it: the
    // residual plus every dropped successor's probability.
    std::optional<Rational> escape;
    if (a.truncated) escape = *a.residual;
    for (std::size_t i = 0; i < a.count; ++i) {
      if (a.targets[i]) {
        wk.targets.push_back(*a.targets[i]);
        if (a.positions != nullptr) wk.positions.insert(wk.positions.end(), a.positions + i * robots_, a.positions + (i + 1) * robots_);
        // Mapped by the integer path's ids when it has them: comparing
        // rationals in a map costs more than the rest of the successor.
        wk.target_values.push_back(a.value_table != 0 ? wk.integer_values.get(a.value_table, a.probability_ids[i], [&] {
          return wk.local_value(*a.probabilities[i]);
        })
                                                      : wk.local_value(*a.probabilities[i]));
      } else {
        b.escape = true;
        if (!escape) escape = Rational(0);
        *escape += *a.probabilities[i];
        ++st.dropped;
      }
    }
    b.count = static_cast<std::uint32_t>(wk.targets.size() - b.target_begin);
    if (escape) b.escape_value = wk.local_value(*escape);
    if (a.value_table != 0) {
      b.coins_value = wk.integer_values.get(a.value_table, a.coins_id, [&] { return wk.local_value(*a.coins); });
    } else {
      b.coins_value = wk.local_value(a.coins != nullptr ? *a.coins : Rational(0));
    }
    wk.actions.push_back(b);
    if (!with_goal || st.goal || a.exact == nullptr) return;
    if (parent == nullptr) {
      exact_parent = decode_configuration(store_->encoding(s), robots_);
      parent = &exact_parent;
    }
    st.goal = (*goal_)(*parent, *a.exact);
  });
  st.action_end = wk.actions.size();
  st.created_end = wk.created.size();
  st.integer = wk.work.integer_states != integer_before;
  st.fallbacks = wk.work.exact_fallbacks - fallbacks_before;
}

std::optional<StopReason> ParallelExpander::expand(const StateStore& store, StateId first, StateId last,
                                                   Monitor& monitor, const Goal* goal) {
  store_ = &store;
  first_ = first;
  last_ = last;
  monitor_ = &monitor;
  goal_ = goal;
  states_.assign(last - first, BatchState{});
  for (auto& wk : workers_) {
    wk->actions.clear();
    wk->targets.clear();
    wk->target_values.clear();
    wk->positions.clear();
    wk->created = StateStore();
    wk->created_collision.clear();
    wk->resolved.clear();
  }
  std::fill(stops_.begin(), stops_.end(), std::nullopt);
  std::fill(errors_.begin(), errors_.end(), nullptr);
  next_.store(first);
  abort_.store(false);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++generation_;
    running_ = threads_.size();
  }
  wake_.notify_all();
  run_worker(0);
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return running_ == 0; });
  }
  store_ = nullptr;
  monitor_ = nullptr;
  for (const std::exception_ptr& e : errors_) {
    if (e) std::rethrow_exception(e);
  }
  for (const auto& s : stops_) {
    if (s) return s;
  }
  return std::nullopt;
}

void ParallelExpander::forget_value_ids() {
  for (auto& wk : workers_) std::fill(wk->global_value.begin(), wk->global_value.end(), kNoValue);
}

void ParallelExpander::release() {
  for (auto& wk : workers_) {
    wk->work.release();
    wk->actions = {};
    wk->targets = {};
    wk->target_values = {};
    wk->positions = {};
    wk->created = StateStore();
    wk->created_collision = {};
    wk->resolved = {};
  }
}

}  // namespace ascat
