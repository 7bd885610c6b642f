#pragma once
// Binary JSON documents: the same document as a .json file, as CBOR (RFC 8949; a number that is
// exactly a float keeps 4 bytes) deflated by zlib, behind a fixed header, so large files (maps)
// are small and quick to read, and come back exactly as written:
//
//   bytes 0-7    magic 0x89 'H' 'S' 'M' '\r' '\n' 0x1a '\n' (as PNG's: a copy in text mode or a
//                file cut short shows)
//   bytes 8-11   container version (2), little-endian uint32
//   bytes 12-15  CRC-32 (zlib's) of the payload, little-endian
//   bytes 16-23  the inflated payload's size in bytes, little-endian uint64
//   bytes 24-31  the payload's size in bytes, little-endian uint64
//   bytes 32-    the payload, deflated: the CBOR's size (little-endian uint64), the CBOR, then
//                every byte string of 64 bytes or more, in document order, each replaced in
//                the CBOR by an 8-byte byte string of its size tagged 0x48534d42 ("HSMB")
//
// Version 1 (read too) held the CBOR alone, every byte string in place.
//
// The document inside keeps its own "format" and "version" keys (CheckJsonFormat).
#include <string>
#include <string_view>

#include "hsm/core/json.h"

namespace hsm {

constexpr int kBinaryJsonVersion = 2;

// Whether `bytes` start with the binary document's magic.
bool IsBinaryJson(std::string_view bytes);
std::string EncodeBinaryJson(const Json& j);
// DataError naming `name`: cut short, a wrong checksum, a container version from a newer hsm,
// a payload that does not inflate or decode.
Json DecodeBinaryJson(std::string_view bytes, const std::string& name);

// Written atomically; IoError on failure. Streamed: beyond the document (taken by value, so a
// temporary is moved in, its byte strings moved out rather than copied), memory stays at a few
// buffers however large the file.
void WriteBinaryJsonFile(const std::string& path, Json j);
// A JSON or a binary JSON file, told apart by the magic (IoError when unreadable, DataError
// when malformed).
Json ReadJsonOrBinaryFile(const std::string& path);

}  // namespace hsm
