// `ascat verify FILE`: re-checks an `ascat-witness/1` certificate from
// scratch (engine/certificate_check.hpp; docs/certificates.md).  Prints
// `VALID` (exit 0) or `INVALID: reason` (exit 1); a malformed or unreadable
// file is an InputError (exit 2, in main()).
#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "engine/certificate_check.hpp"
#include "geometry/errors.hpp"

#include <iostream>

namespace ascat::cli {

int run_verify(const std::vector<std::string>& args) {
  po::options_description d("ascat verify");
  d.add_options()
      ("file", po::value<std::string>(), "the certificate (JSON, format ascat-witness/1); also the first operand")
      ("verbose,v", "after VALID, print informational notes (sizes, loop scale factor)");
  po::positional_options_description pos;
  pos.add("file", 1);
  po::variables_map vm;
  if (!parse_command("verify", d, pos, args, vm)) return 0;
  if (!vm.count("file")) throw InputError("verify needs a certificate FILE (see ascat verify --help)");

  const std::string path = vm["file"].as<std::string>();
  const Json doc = read_json_file(path);
  CheckResult r;
  try {
    r = check_certificate(doc);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
  if (!r.valid) {
    std::cout << "INVALID: " << r.reason << "\n";
    return 1;
  }
  std::cout << "VALID\n";
  if (vm.count("verbose")) {
    for (const std::string& n : r.notes) std::cout << "note: " << n << "\n";
  }
  return 0;
}

}  // namespace ascat::cli
