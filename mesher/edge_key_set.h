// A set of 64-bit edge keys with open addressing (linear probing): 8 bytes a
// slot, 35 to 70 % full, where std::unordered_set took a heap node of its
// own per key (about 40 bytes with the allocator's and the buckets' share).
// The advancing front constrains every edge it builds, so this set holds
// about 1.5 keys per triangle of the face.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace capmesh::mesher {

class EdgeKeySet {
public:
    // Two key values are reserved; edge keys (smaller id << 32 | larger id,
    // ids below 2^31) never take them.
    static constexpr uint64_t kEmpty = ~uint64_t{0};
    static constexpr uint64_t kErased = ~uint64_t{0} - 1;

    bool insert(uint64_t key) {
        if (10 * (size_ + erased_ + 1) > 7 * slots_.size()) grow();  // at most 70 % full
        size_t i = home(key), reuse = slots_.size();
        for (;; i = next(i)) {
            if (slots_[i] == key) return false;
            if (slots_[i] == kErased && reuse == slots_.size()) reuse = i;
            if (slots_[i] == kEmpty) break;
        }
        if (reuse != slots_.size()) {
            slots_[reuse] = key;
            --erased_;
        } else {
            slots_[i] = key;
        }
        ++size_;
        return true;
    }
    bool erase(uint64_t key) {
        const size_t i = find(key);
        if (i == slots_.size()) return false;
        slots_[i] = kErased;
        --size_;
        ++erased_;
        return true;
    }
    // Empties the set and frees its table.
    void clear() {
        std::vector<uint64_t>().swap(slots_);
        size_ = erased_ = 0;
    }
    bool contains(uint64_t key) const { return find(key) != slots_.size(); }
    size_t size() const { return size_; }
    template <class F>
    void for_each(F&& f) const {
        for (uint64_t k : slots_)
            if (k != kEmpty && k != kErased) f(k);
    }

private:
    size_t home(uint64_t key) const {
        // splitmix64's finalizer: consecutive ids spread over the table.
        key = (key ^ (key >> 30)) * 0xbf58476d1ce4e5b9ULL;
        key = (key ^ (key >> 27)) * 0x94d049bb133111ebULL;
        return static_cast<size_t>(key ^ (key >> 31)) & (slots_.size() - 1);
    }
    size_t next(size_t i) const { return (i + 1) & (slots_.size() - 1); }
    size_t find(uint64_t key) const {
        if (slots_.empty()) return slots_.size();
        for (size_t i = home(key);; i = next(i)) {
            if (slots_[i] == key) return i;
            if (slots_[i] == kEmpty) return slots_.size();
        }
    }
    // Doubles until live keys fill at most 35 %, or only drops the erased
    // marks when they were what filled it.
    void grow() {
        size_t capacity = slots_.empty() ? 16 : slots_.size();
        while (20 * (size_ + 1) > 7 * capacity) capacity *= 2;
        std::vector<uint64_t> old(capacity, kEmpty);
        old.swap(slots_);
        erased_ = 0;
        size_ = 0;
        for (uint64_t k : old)
            if (k != kEmpty && k != kErased) {
                size_t i = home(k);
                while (slots_[i] != kEmpty) i = next(i);
                slots_[i] = k;
                ++size_;
            }
    }

    std::vector<uint64_t> slots_;
    size_t size_ = 0;
    size_t erased_ = 0;
};

}  // namespace capmesh::mesher
