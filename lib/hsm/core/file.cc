#include "hsm/core/file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hsm/core/error.h"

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
