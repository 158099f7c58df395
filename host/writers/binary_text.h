// Appending numbers to an output buffer either as text (space-separated, one
// record per line) or as raw little-endian bytes, so one writer can produce
// both the ASCII and the binary variant of a format.
#pragma once

#include <charconv>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <string_view>

namespace capmesh::host {

class RecordWriter {
public:
    // Where full chunks go when the output is streamed (to a file) rather
    // than kept whole in `out`: a mesh of 10^6 triangles is about 70 MB of
    // ASCII MSH, and growing one string to that size briefly held 1.5 times
    // as much again.
    using Sink = std::function<void(std::string_view)>;

    RecordWriter(std::string& out, bool binary, Sink sink = {}) : out_(out), binary_(binary), sink_(std::move(sink)) {}
    bool binary() const { return binary_; }

    RecordWriter& size(std::uint64_t v) { return binary_ ? raw(v) : text(v); }
    RecordWriter& i32(std::int32_t v) { return binary_ ? raw(v) : text(v); }
    // Text: the shortest form that reads back to the same double (std::to_chars),
    // a third of the characters of "%.17g" and several times faster to make.
    RecordWriter& f64(double v) { return binary_ ? raw(v) : text(v); }
    RecordWriter& f32(float v) { return binary_ ? raw(v) : text(v); }
    RecordWriter& u16(std::uint16_t v) { return binary_ ? raw(v) : text(v); }
    // Ends a record: a newline in text mode, nothing in binary mode.
    void end() {
        if (!binary_) {
            if (!out_.empty() && out_.back() == ' ') out_.back() = '\n';
            else out_ += '\n';
        }
        maybe_flush();
    }
    // A line of text in either mode (section markers).
    void line(const std::string& s) {
        out_ += s;
        out_ += '\n';
        maybe_flush();
    }
    // Hands what is left to the sink (nothing without one).
    void flush() {
        if (sink_ && !out_.empty()) {
            sink_(out_);
            out_.clear();
        }
    }

private:
    template <class T>
    RecordWriter& raw(T v) {
        char bytes[sizeof(T)];
        std::memcpy(bytes, &v, sizeof(T));  // the machine is little-endian (checked by the format's header)
        out_.append(bytes, sizeof(T));
        return *this;
    }
    template <class T>
    RecordWriter& text(T v) {
        char buffer[32];
        const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);  // 32 holds any double or 64-bit integer
        out_.append(buffer, r.ptr);
        out_ += ' ';
        return *this;
    }
    // Only at record ends: end() may still turn the last ' ' into '\n'.
    void maybe_flush() {
        if (sink_ && out_.size() >= (1u << 20)) flush();
    }
    std::string& out_;
    bool binary_;
    Sink sink_;
};

}  // namespace capmesh::host
