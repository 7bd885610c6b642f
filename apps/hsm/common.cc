#include "common.h"

#include "hsm/core/file.h"
#include "hsm/core/log.h"

namespace hsm::app {

CLI::App* AddCommand(CLI::App* parent, const std::string& name, const std::string& help) {
  const size_t nl = help.find('\n');
  CLI::App* c = parent->add_subcommand(name, help.substr(0, nl));
  if (nl != std::string::npos) {
    const size_t body = help.find_first_not_of('\n', nl);
    if (body != std::string::npos) c->footer(help.substr(body));
  }
  return c;
}

void AddCommonFlags(CLI::App* cmd, pipeline::RunOptions* f, const std::string& default_out,
                    int which) {
  f->out = default_out;
  if (which & kConfigFlag)
    cmd->add_option("--config", f->config, "YAML config file (unknown keys are errors)")
        ->check(CLI::ExistingFile);
  cmd->add_option("--out", f->out, "output folder")->capture_default_str();
  if (which & kSeedFlag)
    cmd->add_option("--seed", f->seed, "random seed: same inputs and seed, same outputs")
        ->capture_default_str();
  if (which & kThreadsFlag)
    cmd->add_option("--threads", f->threads, "worker threads (results do not depend on it)")
        ->check(CLI::Range(1, 256))
        ->capture_default_str();
  cmd->add_flag("--quiet", f->quiet, "no progress or info messages (errors still print)");
}

void RunInOutputFolder(CLI::App* cmd, const pipeline::RunOptions* f, std::function<void()> run) {
  cmd->callback([cmd, f, run = std::move(run)] {
    std::string name = cmd->get_name();
    for (const CLI::App* p = cmd->get_parent(); p && p->get_parent(); p = p->get_parent())
      name = p->get_name() + " " + name;
    SetQuiet(f->quiet);  // before the lock, which may say what it tidied
    const FolderLock lock(f->out, "hsm " + name);
    run();
  });
}

CLI::Validator NamedExistingFile() {
  return CLI::Validator(
      [](std::string& v) {
        const size_t eq = v.find('=');
        const std::string path =
            eq == std::string::npos || CLI::ExistingFile(v).empty() ? v : v.substr(eq + 1);
        return CLI::ExistingFile(path);
      },
      "FILE");
}

void AddMapFormatFlag(CLI::App* cmd, std::string* format) {
  cmd->add_option("--map-format", *format,
                  "json (maps.json) or binary (maps.hsmb: deflated CBOR, checksummed; much "
                  "smaller and quicker to read)")
      ->check(CLI::IsMember({"json", "binary"}))
      ->capture_default_str();
}

int& ExitStatus() {
  static int status = 0;
  return status;
}

}  // namespace hsm::app
