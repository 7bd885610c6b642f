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

// A file written in pieces and published atomically: the pieces go (buffered) to a temporary
// file beside `path`, which Close() flushes, syncs and renames to `path`. Destroyed without
// Close() (an error, an exception), it removes the temporary file and leaves any earlier `path`
// as it was. Memory stays bounded by the buffer however large the file grows. IoError on
// failure, naming the path.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  void Write(std::string_view data);
  // Overwrites bytes already written, from `offset` (a header whose checksum and sizes are
  // known only at the end); `offset + data.size()` must not pass what was written.
  void WriteAt(size_t offset, std::string_view data);
  void Close();
  const std::string& path() const { return path_; }
  bool closed() const { return fd_ < 0; }

 private:
  void WriteAll(std::string_view data);
  [[noreturn]] void Fail(const std::string& what);
  std::string path_, tmp_, buf_;
  size_t written_ = 0;  // bytes passed to write(2)
  int fd_ = -1;
};
// Sole use of an output folder while a run writes into it: an advisory lock (flock) on
// <folder>/.hsm.lock, held until destruction. The kernel drops the lock when its process dies,
// so a run killed with -9 never leaves the folder stuck; the file (which names the holder) is
// removed on release. Acquiring creates the folder, removes temporary files (AtomicFileWriter's)
// that a killed run left in it or its subfolders, and throws IoError when another live process
// holds the folder, naming it. On release, a folder that this lock created and that stayed
// empty is removed again, so a failed run leaves no empty output folder behind.
class FolderLock {
 public:
  // `holder` describes this run in the lock file (e.g. "hsm map-replay").
  FolderLock(std::string folder, const std::string& holder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  const std::string& folder() const { return folder_; }
  static constexpr const char* kFileName = ".hsm.lock";

 private:
  std::string folder_, path_;
  int fd_ = -1;
  bool created_ = false;
};
// Whether `name` is a temporary file of AtomicFileWriter ("<name>.tmp.<pid>"); *pid gets its pid.
bool IsAtomicTempName(const std::string& name, long* pid);

// Folder part of a path ("." when none).
std::string DirName(const std::string& path);
// a/b joined with a separator.
std::string JoinPath(const std::string& a, const std::string& b);
// The path of `path` below the folder `root` it was found in ("sub/name.pcd"), taken from the
// paths as written: symbolic links are not followed (a link's target elsewhere would otherwise
// give "../../elsewhere" and outputs named after it would land outside the output folder).
// DataError when the path does not lie below root.
std::string PathBelow(const std::string& path, const std::string& root);

}  // namespace hsm
