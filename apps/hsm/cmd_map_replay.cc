#include "common.h"
namespace hsm::app {
void RegisterMapReplay(CLI::App&) {}
}  // namespace hsm::app
