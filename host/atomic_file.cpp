#include "atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace capmesh::host {

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
    write_file_atomically(path, [&](const std::function<void(std::string_view)>& write) { write(contents); });
}

void write_file_atomically(const std::filesystem::path& path, const ContentsProducer& produce) {
    const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
    const std::filesystem::path temp =
        dir / ("." + path.filename().string() + ".tmp" + std::to_string(static_cast<long>(::getpid())));
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error(path.string() + ": cannot write the file (is the folder there and writable?)");
        try {
            produce([&](std::string_view piece) { out.write(piece.data(), static_cast<std::streamsize>(piece.size())); });
        } catch (...) {
            out.close();
            std::remove(temp.c_str());
            throw;
        }
        out.flush();
        if (!out) {
            out.close();
            std::remove(temp.c_str());
            throw std::runtime_error(path.string() + ": writing failed (disk full?)");
        }
    }
    std::error_code ec;
    std::filesystem::rename(temp, path, ec);
    if (ec) {
        std::remove(temp.c_str());
        throw std::runtime_error(path.string() + ": cannot replace the file: " + ec.message());
    }
}

}  // namespace capmesh::host
