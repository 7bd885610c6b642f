#include "common.h"
namespace hsm::app {
void RegisterGenerate(CLI::App&) {}
}  // namespace hsm::app
