// An append-only array in fixed blocks: growing it never copies, so it has
// no moment with the old and the new storage both alive (a std::vector of
// 10^6 triangles held 2.5 times its size while it grew, the face mesher's
// peak memory) and wastes at most one block.
#pragma once

#include <cstddef>
#include <vector>

namespace capmesh::mesher {

template <class T, std::size_t kShift = 15>
class BlockArray {
public:
    static constexpr std::size_t kBlock = std::size_t{1} << kShift;

    std::size_t size() const { return size_; }
    T& operator[](std::size_t i) { return blocks_[i >> kShift][i & (kBlock - 1)]; }
    const T& operator[](std::size_t i) const { return blocks_[i >> kShift][i & (kBlock - 1)]; }
    T& emplace_back() {
        if ((size_ & (kBlock - 1)) == 0) {
            blocks_.emplace_back();
            blocks_.back().reserve(kBlock);
        }
        ++size_;
        return blocks_.back().emplace_back();
    }

private:
    std::vector<std::vector<T>> blocks_;
    std::size_t size_ = 0;
};

}  // namespace capmesh::mesher
