#include "common.h"
namespace hsm::app {
void RegisterMapQuery(CLI::App&) {}
}  // namespace hsm::app
