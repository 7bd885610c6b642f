#pragma once
// File helpers: whole-file reads with clear errors, and atomic writes (temporary file in the
// same folder, flushed, then renamed) so an interrupted run never leaves a truncated output.
#include <string>
#include <string_view>

namespace hsm {

// Throws IoError naming the path when the file cannot be read.
std::string ReadTextFile(const std::string& path);
bool FileExists(const std::string& path);
// Creates the folder and its parents; throws IoError on failure.
void MakeDirs(const std::string& path);
// Writes `content` to `path` atomically. Throws IoError; leaves no temporary file behind.
void AtomicWriteFile(const std::string& path, std::string_view content);
// Folder part of a path ("." when none).
std::string DirName(const std::string& path);
// a/b joined with a separator.
std::string JoinPath(const std::string& a, const std::string& b);

}  // namespace hsm
