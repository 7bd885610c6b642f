// hsm: human-context semantic mapping for office service robots. One binary, one subcommand per
// stage; docs/commands/ describes every one.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <exception>

#include "common.h"
#include "hsm/core/error.h"
#include "hsm/core/version.h"

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) then fails the write with EFBIG, which becomes a clear error
  // naming the file, instead of killing the process with SIGXFSZ mid-file.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{
      "hsm: human-context semantic mapping for office service robots.\n"
      "Infers people's context (concentrating, tired, relaxed, napping, social, neutral), builds\n"
      "spatial-temporal context maps and evaluates them.\n\n"
      "Examples:\n"
      "  hsm extract skeleton $HSM_DATA/skeletons/kard --format kard --out out/kard\n"
      "  hsm train skeleton out/kard/features.csv --mapping datasets/kard/office-contexts.yaml\n"
      "  hsm map-replay --timeline $HSM_DATA/timelines/aruba --out out/aruba\n"
      "  hsm map-query out/aruba/maps.json --place Living_Room --time 'day 3 14:00'\n"
      "  hsm eval timeline $HSM_DATA/timelines/aruba --out out/ecai\n"
      "Exit codes: 0 ok, 1 data or runtime error, 2 usage or config error, 3 a figure regressed\n"
      "(eval compare)."};
  app.set_version_flag("--version", std::string("hsm ") + hsm::VersionString());
  app.require_subcommand(1);
  hsm::app::RegisterExtract(app);
  hsm::app::RegisterTrain(app);
  hsm::app::RegisterClassify(app);
  hsm::app::RegisterFitLogistic(app);
  hsm::app::RegisterMapReplay(app);
  hsm::app::RegisterMapQuery(app);
  hsm::app::RegisterMapMerge(app);
  hsm::app::RegisterEval(app);
  hsm::app::RegisterGenerate(app);
  hsm::app::RegisterSimulate(app);
  hsm::app::RegisterPlan(app);
  hsm::app::RegisterRender(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : hsm::kExitUsage;
  } catch (const hsm::Error& e) {
    std::fprintf(stderr, "hsm: error: %s\n", e.what());
    return e.exit_code();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hsm: error: %s\n", e.what());
    return hsm::kExitData;
  }
  return hsm::app::ExitStatus();
}
