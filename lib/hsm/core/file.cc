#include "hsm/core/file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hsm/core/error.h"
#include "hsm/core/log.h"

namespace hsm {

std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  HSM_CHECK(in.good(), IoError, path, ": cannot open: ", std::strerror(errno));
  // One read of the whole file when its size is known (regular files), else streamed.
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size >= 0) {
    std::string out(static_cast<size_t>(size), '\0');
    in.seekg(0, std::ios::beg);
    in.read(out.data(), size);
    HSM_CHECK(!in.bad() && in.gcount() == size, IoError, path, ": read error");
    return out;
  }
  in.clear();
  in.seekg(0, std::ios::beg);
  std::ostringstream ss;
  ss << in.rdbuf();
  HSM_CHECK(!in.bad(), IoError, path, ": read error");
  return ss.str();
}

bool FileExists(const std::string& path) {
  std::error_code ec;  // a name too long or a permission problem is "does not exist", no throw
  return std::filesystem::exists(path, ec);
}

void MakeDirs(const std::string& path) {
  if (path.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  HSM_CHECK(!ec, IoError, path, ": cannot create folder: ", ec.message());
}

std::string DirName(const std::string& path) {
  auto p = std::filesystem::path(path).parent_path().string();
  return p.empty() ? "." : p;
}

std::string JoinPath(const std::string& a, const std::string& b) {
  return (std::filesystem::path(a) / b).string();
}

void AtomicWriteFile(const std::string& path, std::string_view content) {
  AtomicFileWriter w(path);
  w.Write(content);
  w.Close();
}

namespace {
constexpr size_t kWriteBuffer = size_t{1} << 20;  // bytes buffered before a write(2)
}  // namespace

AtomicFileWriter::AtomicFileWriter(std::string path)
    : path_(std::move(path)), tmp_(path_ + ".tmp." + std::to_string(::getpid())) {
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  HSM_CHECK(fd_ >= 0, IoError, path_, ": cannot write: ", std::strerror(errno));
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ < 0) return;
  ::close(fd_);
  ::unlink(tmp_.c_str());
}

void AtomicFileWriter::Fail(const std::string& what) {
  const std::string err = std::strerror(errno);
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(tmp_.c_str());
  throw IoError(path_ + ": " + what + " failed: " + err);
}

void AtomicFileWriter::WriteAll(std::string_view data) {
  size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd_, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      Fail("write");
    }
    done += static_cast<size_t>(n);
  }
  written_ += data.size();
}

void AtomicFileWriter::WriteAt(size_t offset, std::string_view data) {
  HSM_CHECK(fd_ >= 0, IoError, path_, ": write after Close()");
  HSM_CHECK(offset + data.size() <= written_ + buf_.size(), IoError, path_,
            ": overwriting bytes not written yet");
  WriteAll(buf_);
  buf_.clear();
  size_t done = 0;
  while (done < data.size()) {
    const ssize_t n =
        ::pwrite(fd_, data.data() + done, data.size() - done, static_cast<off_t>(offset + done));
    if (n < 0) {
      if (errno == EINTR) continue;
      Fail("write");
    }
    done += static_cast<size_t>(n);
  }
}

void AtomicFileWriter::Write(std::string_view data) {
  HSM_CHECK(fd_ >= 0, IoError, path_, ": write after Close()");
  if (buf_.size() + data.size() > kWriteBuffer) {
    WriteAll(buf_);
    buf_.clear();
  }
  if (data.size() >= kWriteBuffer)
    WriteAll(data);  // large pieces go straight to the file
  else
    buf_.append(data);
}

void AtomicFileWriter::Close() {
  if (fd_ < 0) return;
  WriteAll(buf_);
  buf_.clear();
  if (::fsync(fd_) != 0) Fail("flush");
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp_.c_str());
    throw IoError(path_ + ": flush failed: " + err);
  }
  if (::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp_.c_str());
    throw IoError(path_ + ": rename failed: " + err);
  }
}

bool IsAtomicTempName(const std::string& name, long* pid) {
  const size_t at = name.rfind(".tmp.");
  if (at == std::string::npos || at == 0 || at + 5 >= name.size()) return false;
  long v = 0;
  for (size_t i = at + 5; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9' || v > 1'000'000'000) return false;
    v = v * 10 + (name[i] - '0');
  }
  *pid = v;
  return true;
}

namespace {

bool ProcessAlive(long pid) { return pid > 0 && (::kill(pid, 0) == 0 || errno == EPERM); }

// Removes AtomicFileWriter temporaries of dead processes in `dir` and its subfolders down to
// `depth` more levels (symbolic links are not followed).
void RemoveStaleTemps(const std::filesystem::path& dir, int depth) {
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code e;
    if (it->is_symlink(e)) continue;
    if (it->is_directory(e)) {
      if (depth > 0) RemoveStaleTemps(it->path(), depth - 1);
      continue;
    }
    long pid = 0;
    if (IsAtomicTempName(it->path().filename().string(), &pid) && pid != ::getpid() &&
        !ProcessAlive(pid) && std::filesystem::remove(it->path(), e))
      LogInfo("removed " + it->path().string() + ", left by an interrupted run");
  }
}

std::string NowUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

FolderLock::FolderLock(std::string folder, const std::string& holder)
    : folder_(std::move(folder)), path_(JoinPath(folder_, kFileName)) {
  created_ = !FileExists(folder_);
  MakeDirs(folder_);
  for (int attempt = 0;; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    HSM_CHECK(fd_ >= 0, IoError, folder_,
              ": cannot write in the output folder: ", std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      char who[512] = {};
      const ssize_t n = ::pread(fd_, who, sizeof who - 1, 0);
      std::string by = n > 0 ? std::string(who, static_cast<size_t>(n)) : std::string();
      while (!by.empty() && (by.back() == '\n' || by.back() == '\r')) by.pop_back();
      if (err == ENOLCK || err == EOPNOTSUPP || err == ENOSYS) {
        LogWarning(folder_ + ": this file system cannot lock files (" + std::strerror(err) +
                   "); nothing stops another run from writing here at the same time");
        break;  // keep fd_ so the lock file is still removed on release
      }
      ::close(fd_);
      fd_ = -1;
      HSM_CHECK(err != EWOULDBLOCK, IoError, folder_,
                ": the output folder is in use by another run (",
                by.empty() ? std::string("holder unknown") : by,
                "); wait for it to finish or choose another --out");
      throw IoError(folder_ + ": cannot lock " + path_ + ": " + std::strerror(err));
    }
    // The holder before us removes the file as it lets go: then lock the file now at the path.
    struct stat held = {};
    struct stat at = {};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &at) == 0 && held.st_dev == at.st_dev &&
        held.st_ino == at.st_ino)
      break;
    ::close(fd_);
    fd_ = -1;
    HSM_CHECK(attempt < 100, IoError, folder_, ": cannot lock ", path_,
              ": it keeps being replaced");
  }
  const std::string me =
      internal::Concat("pid ", ::getpid(), ", ", holder, ", since ", NowUtc(), "\n");
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) < 0)
    LogWarning(path_ + ": cannot record this run in the lock file: " + std::strerror(errno));
  RemoveStaleTemps(folder_, 2);
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still held: the next run sees a new file (see above)
  ::close(fd_);
  if (created_) ::rmdir(folder_.c_str());  // only when empty
}

std::string PathBelow(const std::string& path, const std::string& root) {
  const std::filesystem::path rel =
      std::filesystem::path(path).lexically_normal().lexically_relative(
          std::filesystem::path(root).lexically_normal());
  const std::string s = rel.generic_string();
  HSM_CHECK(!s.empty() && !rel.is_absolute() && s != "." && s.rfind("..", 0) != 0, DataError, path,
            ": not below the folder ", root);
  return s;
}

}  // namespace hsm
