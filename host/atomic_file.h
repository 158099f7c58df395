// Writing output files so that a failed or interrupted run never leaves a
// half-written file: write a temporary beside the target, then rename.
#pragma once

#include <filesystem>
#include <string_view>

namespace capmesh::host {

// Throws std::runtime_error naming the path when the file cannot be written.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace capmesh::host
