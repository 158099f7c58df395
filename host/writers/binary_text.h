// Appending numbers to an output buffer either as text (space-separated, one
// record per line) or as raw little-endian bytes, so one writer can produce
// both the ASCII and the binary variant of a format.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

namespace capmesh::host {

class RecordWriter {
public:
    RecordWriter(std::string& out, bool binary) : out_(out), binary_(binary) {}
    bool binary() const { return binary_; }

    RecordWriter& size(std::uint64_t v) { return binary_ ? raw(v) : text(std::to_string(v)); }
    RecordWriter& i32(std::int32_t v) { return binary_ ? raw(v) : text(std::to_string(v)); }
    RecordWriter& f64(double v) {
        if (binary_) return raw(v);
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.17g", v);
        return text(buffer);
    }
    RecordWriter& f32(float v) { return binary_ ? raw(v) : f64(v); }
    RecordWriter& u16(std::uint16_t v) { return binary_ ? raw(v) : text(std::to_string(v)); }
    // Ends a record: a newline in text mode, nothing in binary mode.
    void end() {
        if (binary_) return;
        if (!out_.empty() && out_.back() == ' ') out_.back() = '\n';
        else out_ += '\n';
    }
    // A line of text in either mode (section markers).
    void line(const std::string& s) {
        out_ += s;
        out_ += '\n';
    }

private:
    template <class T>
    RecordWriter& raw(T v) {
        char bytes[sizeof(T)];
        std::memcpy(bytes, &v, sizeof(T));  // the machine is little-endian (checked by the format's header)
        out_.append(bytes, sizeof(T));
        return *this;
    }
    RecordWriter& text(const std::string& s) {
        out_ += s;
        out_ += ' ';
        return *this;
    }
    std::string& out_;
    bool binary_;
};

}  // namespace capmesh::host
