#pragma once
// The channel between kin and its H5MD reader process, kin-h5md-reader (DESIGN.md, "H5MD in a
// process of its own"). libhdf5 crashes and loops on some damaged files; read in a child, that
// becomes one line about the file. Requests go to the child's stdin (a socket), each an op byte,
// a u32 payload length and the payload. Replies come back on its stdout (a pipe) as records of
// the kin frame stream (tag, u64 length, payload, CRC-32): a frame is the stream's own FRAM
// record, its payload byte for byte. The CRC is left 0 and not checked: a pipe between two
// processes damages nothing, a child that stops is seen as the pipe's end, and the two CRCs
// were a tenth of the time of reading a frame (bench/README.md, "H5MD in a process of its own").
#include <cstdint>
#include <string_view>

namespace kin::formats::h5md_channel {

// Bumped with any change of the requests or replies; the child refuses another's.
inline constexpr std::uint32_t kProtocol = 1;
inline constexpr std::string_view kProgram = "kin-h5md-reader";

// Requests. Columns and Dimension set what the next frames are read with, Pass passes over
// frames (u64 count; H5MD's skip() reads nothing and cannot fail, so kin sends its skips on
// together with the next read and none of them is answered); Next reads a frame.
enum Op : char { kColumns = 'C', kDimension = 'D', kPass = 'P', kNext = 'N' };

// Replies, records of the kin frame stream. OPEN (u64: the file's frames) once the file is
// open; before a reply, NOTE and WARN for each note or warning the reader added meanwhile; FRAM
// a frame, DONE the end, FAIL an error (u8 kind, then its message).
inline constexpr std::string_view kOpen("OPEN", 4), kNote("NOTE", 4), kWarn("WARN", 4), kFrame("FRAM", 4),
    kDone("DONE", 4), kFail("FAIL", 4);
// What a FAIL says was thrown, thrown again in kin as it was: kin::Error, kin::UsageError,
// kin::FileError, std::bad_alloc, another std::exception; or, kVersion, the child is another
// kin's (its message: which).
enum Failure : std::uint8_t { kError = 0, kUsage = 1, kFile = 2, kMemory = 3, kOther = 4, kVersion = 5 };

}  // namespace kin::formats::h5md_channel
