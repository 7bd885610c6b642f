#pragma once

namespace hsm {
// `git describe` of the source tree at build time (generated, see cmake/GitVersion.cmake).
const char* VersionString();
}  // namespace hsm
