#pragma once

// File access for the core (QtCore): whole-file reads with size limits and atomic writes.

#include <functional>
#include <optional>
#include <string>

namespace lpg::io {

//! Reads a whole file. On failure returns nullopt and sets `error` to a one-line reason.
std::optional<std::string> readFile(const std::string& path, std::string& error,
                                    std::size_t maxBytes = 512u << 20);

//! Receives chunks of output; returns false to abort (the target is then left untouched).
using ChunkWriter = std::function<bool(const char* data, std::size_t size)>;

//! Writes a file atomically (QSaveFile: temporary file + rename). `produce` writes the content
//! through the ChunkWriter it is given and returns false to abort. Returns false with a
//! one-line reason on failure; the previous file, if any, is then unchanged and no partial
//! file exists under `path`.
bool writeFileAtomically(const std::string& path,
                         const std::function<bool(const ChunkWriter&)>& produce,
                         std::string& error);

//! Convenience: writes `content` atomically.
bool writeFileAtomically(const std::string& path, const std::string& content, std::string& error);

//! Checks that `path` can be created: its directory exists and is writable.
bool checkWritable(const std::string& path, std::string& error);

} // namespace lpg::io
