#pragma once
// File helpers that keep the "nothing half-written" promise: outputs are written to a
// temporary file in the same folder and renamed into place only when complete.
#include <filesystem>
#include <string>
#include <string_view>

namespace tarsus {

// Reads a whole file, or standard input when path is "-". Throws InputError naming the
// path when it cannot be read.
std::string read_text_file(const std::string& path);

// Writes content atomically (temp file + rename). Throws InputError when the folder does
// not exist or is not writable.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace tarsus
