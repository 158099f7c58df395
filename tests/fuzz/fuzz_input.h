// Reading structured values out of a fuzzer's bytes: every call succeeds,
// returning zeros once the bytes run out, so each input decodes to something.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace capmesh::fuzz {

class FuzzInput {
public:
    FuzzInput(const uint8_t* data, size_t size) : data_(data), size_(size) {}

    uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
    // An integer in [lo, hi].
    int in_range(int lo, int hi) { return lo + static_cast<int>(byte() % static_cast<unsigned>(hi - lo + 1)); }
    // A double in [lo, hi] on a 16-bit grid: finite by construction.
    double real(double lo, double hi) {
        const unsigned v = static_cast<unsigned>(byte()) << 8 | byte();
        return lo + (hi - lo) * v / 65535.0;
    }
    bool flag() { return byte() & 1; }
    size_t left() const { return size_ - at_; }

private:
    const uint8_t* data_;
    size_t size_;
    size_t at_ = 0;
};

}  // namespace capmesh::fuzz
