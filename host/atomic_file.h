// Writing output files so that a failed or interrupted run never leaves a
// half-written file: write a temporary beside the target, then rename.
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace capmesh::host {

// Throws std::runtime_error naming the path when the file cannot be written.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

// The same for contents made in pieces: `produce` is called once and hands
// each piece to the function it gets. If it throws, nothing is written.
using ContentsProducer = std::function<void(const std::function<void(std::string_view)>& write)>;
void write_file_atomically(const std::filesystem::path& path, const ContentsProducer& produce);

}  // namespace capmesh::host
