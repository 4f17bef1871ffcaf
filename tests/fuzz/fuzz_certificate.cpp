// Fuzz harness: certificates, through what `ascat verify` runs on a file's
// text: parse_json() (engine/io/json_io.hpp), certificate_from_json()
// (engine/certificate/certificate.hpp), then check_certificate()
// (engine/certificate/certificate_check.hpp).  Expected outcomes: an InputError (a
// malformed document), or a verdict.  Properties checked:
//  - every message is one line: an InputError is short and has no control
//    character but line breaks (cli/main.cpp turns those into spaces); an
//    INVALID reason, printed as it is, has none at all;
//  - a verdict is consistent: VALID has no reason and counts the listed
//    states, INVALID has a reason;
//  - the verdict depends on the document only: the document printed and
//    parsed again is equal and gets the same verdict;
//  - reading and writing agree: the certificate read, written with
//    certificate_to_json() and read again, is written the same and gets the
//    same verdict.
// Inputs over 64 KiB are skipped: a certificate that large is legitimate
// (the checker's work grows with it) and only slows the fuzzer down.
#include "engine/certificate/certificate_check.hpp"
#include "tests/fuzz/harness.hpp"

using namespace ascat;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return 0;
  const std::string text = fuzz::text_of(data, size);
  Json doc;
  Json written;
  CheckResult r;
  try {
    doc = parse_json(text, "certificate 'fuzz.json'");
    const Certificate c = certificate_from_json(doc);
    written = certificate_to_json(c);
    r = check_certificate(c);
  } catch (const InputError& e) {
    fuzz::check_rejection(e);
    return 0;
  }
  if (r.valid) {
    FUZZ_CHECK(r.reason.empty(), "VALID with a reason: %s", r.reason.c_str());
    FUZZ_CHECK(doc.contains("states") && r.states == doc["states"].size(), "VALID counts %zu states",
               r.states);
  } else {
    FUZZ_CHECK(!r.reason.empty(), "INVALID without a reason");
    FUZZ_CHECK(fuzz::printable(r.reason), "INVALID reason with a control character: %s", r.reason.c_str());
  }

  // The same document, printed and read again; the certificate written and
  // read again.
  for (const Json* d : {&doc, &written}) {
    Json again;
    CheckResult r2;
    try {
      again = parse_json(d->dump(), "certificate 'again.json'");
      const Certificate c = certificate_from_json(again);
      FUZZ_CHECK(certificate_to_json(c) == written, "the certificate is written differently after a round trip");
      r2 = check_certificate(c);
    } catch (const InputError& e) {
      FUZZ_CHECK(false, "the printed document is rejected: %s", e.what());
    }
    FUZZ_CHECK(again == *d, "the printed document differs after parsing");
    FUZZ_CHECK(r2.valid == r.valid && r2.reason == r.reason, "a different verdict for the same document: %s / %s",
               r.reason.c_str(), r2.reason.c_str());
  }
  return 0;
}
