#pragma once
// An std::ostream whose bytes go, in pieces of up to 64 KB and in order, to a function: how a
// large document (nlohmann's operator<<, to_cbor) is serialised to a file or a compressor
// without its whole text ever being held in memory.
#include <functional>
#include <ostream>
#include <streambuf>
#include <string_view>
#include <vector>

namespace hsm {

class ChunkStream : public std::ostream {
 public:
  using Sink = std::function<void(std::string_view)>;
  explicit ChunkStream(Sink sink) : std::ostream(nullptr), buf_(std::move(sink)) {
    rdbuf(&buf_);
    exceptions(std::ios::badbit);  // an exception from the sink is rethrown, not swallowed
  }
  // Hands the buffered bytes to the sink; call before the sink's output is used.
  void Drain() { buf_.pubsync(); }

 private:
  class Buf : public std::streambuf {
   public:
    explicit Buf(Sink sink) : sink_(std::move(sink)), data_(1 << 16) {
      setp(data_.data(), data_.data() + data_.size());
    }

   protected:
    int_type overflow(int_type c) override {
      Flush();
      if (!traits_type::eq_int_type(c, traits_type::eof())) {
        *pptr() = traits_type::to_char_type(c);
        pbump(1);
      }
      return traits_type::not_eof(c);
    }
    std::streamsize xsputn(const char* s, std::streamsize n) override {
      if (n >= static_cast<std::streamsize>(data_.size())) {  // large pieces pass straight on
        Flush();
        sink_(std::string_view(s, static_cast<size_t>(n)));
        return n;
      }
      return std::streambuf::xsputn(s, n);
    }
    int sync() override {
      Flush();
      return 0;
    }

   private:
    void Flush() {
      if (pptr() > pbase()) sink_(std::string_view(pbase(), static_cast<size_t>(pptr() - pbase())));
      setp(data_.data(), data_.data() + data_.size());
    }
    Sink sink_;
    std::vector<char> data_;
  };
  Buf buf_;
};

}  // namespace hsm
