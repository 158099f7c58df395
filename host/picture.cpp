#include "picture.h"

#include "geom/quality.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <stdexcept>

#include <zlib.h>

namespace capmesh::host {

namespace {

using geom::P3;

struct Rgb {
    double r, g, b;
};

// gamma 0 red, 0.5 yellow, 1 green.
Rgb quality_colour(double g) {
    g = std::clamp(g, 0.0, 1.0);
    return g < 0.5 ? Rgb{1, 2 * g, 0.1} : Rgb{2 - 2 * g, 0.8 + 0.2 * (1 - g), 0.1};
}

// The view: screen x, y and depth z for each node.
struct View {
    std::vector<P3> screen;
    std::vector<double> facing;  // per triangle, |n . view| in [0, 1]
    std::vector<double> gamma;   // per triangle
};

View project(const MeshData& m, const Picture& pic, double margin) {
    View v;
    P3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const auto& n : m.nodes)
        for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], n.p[c]), hi[c] = std::max(hi[c], n.p[c]);
    // Look along the thinnest box direction, tilted by 30 and 20 degrees.
    int thin = 0;
    for (int c = 1; c < 3; ++c)
        if (hi[c] - lo[c] < hi[thin] - lo[thin]) thin = c;
    const int a = (thin + 1) % 3, b = (thin + 2) % 3;
    const double t1 = 30 * M_PI / 180, t2 = 20 * M_PI / 180;
    P3 dir{0, 0, 0}, right{0, 0, 0}, up{0, 0, 0};
    dir[thin] = std::cos(t1) * std::cos(t2);
    dir[a] = std::sin(t1) * std::cos(t2);
    dir[b] = std::sin(t2);
    P3 helper{0, 0, 0};
    helper[b] = 1;
    right = geom::cross(helper, dir);
    right = {right[0] / geom::norm(right), right[1] / geom::norm(right), right[2] / geom::norm(right)};
    up = geom::cross(dir, right);
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    std::vector<P3> raw;
    for (const auto& n : m.nodes) {
        const P3 p{n.p[0], n.p[1], n.p[2]};
        raw.push_back({geom::dot(p, right), geom::dot(p, up), geom::dot(p, dir)});
        x0 = std::min(x0, raw.back()[0]), x1 = std::max(x1, raw.back()[0]);
        y0 = std::min(y0, raw.back()[1]), y1 = std::max(y1, raw.back()[1]);
    }
    const double scale = std::min((pic.width - 2 * margin) / std::max(x1 - x0, 1e-300),
                                  (pic.height - 2 * margin) / std::max(y1 - y0, 1e-300));
    const double ox = 0.5 * (pic.width - scale * (x1 - x0)), oy = 0.5 * (pic.height - scale * (y1 - y0));
    for (const auto& r : raw) v.screen.push_back({ox + scale * (r[0] - x0), pic.height - (oy + scale * (r[1] - y0)), r[2]});
    for (const auto& t : m.triangles) {
        const P3 p0{m.nodes[static_cast<size_t>(t.nodes[0])].p[0], m.nodes[static_cast<size_t>(t.nodes[0])].p[1], m.nodes[static_cast<size_t>(t.nodes[0])].p[2]};
        const P3 p1{m.nodes[static_cast<size_t>(t.nodes[1])].p[0], m.nodes[static_cast<size_t>(t.nodes[1])].p[1], m.nodes[static_cast<size_t>(t.nodes[1])].p[2]};
        const P3 p2{m.nodes[static_cast<size_t>(t.nodes[2])].p[0], m.nodes[static_cast<size_t>(t.nodes[2])].p[1], m.nodes[static_cast<size_t>(t.nodes[2])].p[2]};
        const P3 n = geom::cross(geom::sub(p1, p0), geom::sub(p2, p0));
        const double len = geom::norm(n);
        v.facing.push_back(len > 0 ? std::abs(geom::dot(n, dir)) / len : 0);
        v.gamma.push_back(geom::gamma_quality(p0, p1, p2));
    }
    return v;
}

Rgb shaded(double gamma, double facing) {
    const Rgb c = quality_colour(gamma);
    const double light = 0.45 + 0.55 * facing;
    return {c.r * light, c.g * light, c.b * light};
}

std::string hex(const Rgb& c) {
    char s[8];
    std::snprintf(s, sizeof s, "#%02x%02x%02x", static_cast<int>(std::clamp(c.r, 0.0, 1.0) * 255),
                  static_cast<int>(std::clamp(c.g, 0.0, 1.0) * 255), static_cast<int>(std::clamp(c.b, 0.0, 1.0) * 255));
    return s;
}

std::string svg_header(const Picture& pic) {
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(pic.width) + "\" height=\"" +
           std::to_string(pic.height) + "\" viewBox=\"0 0 " + std::to_string(pic.width) + " " +
           std::to_string(pic.height) + "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
}

std::string legend(const Picture& pic) {
    std::string s;
    for (int i = 0; i < 10; ++i)
        s += "<rect x=\"" + std::to_string(pic.width - 230 + 20 * i) + "\" y=\"" + std::to_string(pic.height - 30) +
             "\" width=\"20\" height=\"12\" fill=\"" + hex(quality_colour((i + 0.5) / 10)) + "\"/>\n";
    s += "<text x=\"" + std::to_string(pic.width - 300) + "\" y=\"" + std::to_string(pic.height - 20) +
         "\" font-family=\"sans-serif\" font-size=\"12\">gamma 0</text>\n<text x=\"" + std::to_string(pic.width - 25) +
         "\" y=\"" + std::to_string(pic.height - 20) + "\" font-family=\"sans-serif\" font-size=\"12\">1</text>\n";
    return s;
}

// PNG: chunks carry zlib's CRC-32, rows are compressed by zlib.
void put32(std::string& s, std::uint32_t v) {
    for (int k = 3; k >= 0; --k) s += static_cast<char>((v >> (8 * k)) & 0xff);
}

void chunk(std::string& png, const char* type, const std::string& data) {
    put32(png, static_cast<std::uint32_t>(data.size()));
    std::string body = std::string(type, 4) + data;
    png += body;
    put32(png, static_cast<std::uint32_t>(::crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
}

std::string encode_png(const std::vector<unsigned char>& rgb, int w, int h) {
    std::string raw;
    for (int y = 0; y < h; ++y) {
        raw += '\0';  // filter: none
        raw.append(reinterpret_cast<const char*>(&rgb[static_cast<size_t>(y) * static_cast<size_t>(w) * 3]), static_cast<size_t>(w) * 3);
    }
    // zlib-compressed rows (the PNG IDAT stream is exactly a zlib stream).
    uLongf size = compressBound(static_cast<uLong>(raw.size()));
    std::string z(size, '\0');
    if (compress2(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
                  static_cast<uLong>(raw.size()), 6) != Z_OK)
        throw std::runtime_error("could not compress the picture");
    z.resize(size);
    std::string png = "\x89PNG\r\n\x1a\n";
    std::string ihdr;
    put32(ihdr, static_cast<std::uint32_t>(w));
    put32(ihdr, static_cast<std::uint32_t>(h));
    ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit RGB
    chunk(png, "IHDR", ihdr);
    chunk(png, "IDAT", z);
    chunk(png, "IEND", "");
    return png;
}

}  // namespace

std::string render_svg(const MeshData& m, const Picture& pic) {
    const View v = project(m, pic, 40);
    std::vector<size_t> order(m.triangles.size());
    std::iota(order.begin(), order.end(), 0);
    auto depth = [&](size_t i) {
        const auto& t = m.triangles[i];
        return v.screen[static_cast<size_t>(t.nodes[0])][2] + v.screen[static_cast<size_t>(t.nodes[1])][2] +
               v.screen[static_cast<size_t>(t.nodes[2])][2];
    };
    std::sort(order.begin(), order.end(), [&](size_t x, size_t y) { return depth(x) > depth(y); });  // far first
    std::string s = svg_header(pic);
    s += "<g stroke=\"#202020\" stroke-width=\"0.4\" stroke-linejoin=\"round\">\n";
    char buffer[160];
    for (size_t i : order) {
        const auto& t = m.triangles[i];
        s += "<polygon points=\"";
        for (int c = 0; c < 3; ++c) {
            const P3& p = v.screen[static_cast<size_t>(t.nodes[c])];
            std::snprintf(buffer, sizeof buffer, "%.1f,%.1f ", p[0], p[1]);
            s += buffer;
        }
        s += "\" fill=\"" + hex(shaded(v.gamma[i], v.facing[i])) + "\"/>\n";
    }
    s += "</g>\n" + legend(pic) + "</svg>\n";
    return s;
}

std::string render_png(const MeshData& m, const Picture& pic) {
    const View v = project(m, pic, 40);
    const int w = pic.width, h = pic.height;
    std::vector<unsigned char> rgb(static_cast<size_t>(w) * static_cast<size_t>(h) * 3, 255);
    std::vector<double> zbuf(static_cast<size_t>(w) * static_cast<size_t>(h), 1e300);
    for (size_t i = 0; i < m.triangles.size(); ++i) {
        const auto& t = m.triangles[i];
        const P3 &a = v.screen[static_cast<size_t>(t.nodes[0])], &b = v.screen[static_cast<size_t>(t.nodes[1])],
                 &c = v.screen[static_cast<size_t>(t.nodes[2])];
        const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        if (std::abs(area) < 1e-12) continue;
        const Rgb colour = shaded(v.gamma[i], v.facing[i]);
        // Edge lengths in pixels, for drawing edges as thin dark bands.
        const double la = std::hypot(c[0] - b[0], c[1] - b[1]), lb = std::hypot(c[0] - a[0], c[1] - a[1]),
                     lc = std::hypot(b[0] - a[0], b[1] - a[1]);
        const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a[0], b[0], c[0]}))));
        const int x1 = std::min(w - 1, static_cast<int>(std::ceil(std::max({a[0], b[0], c[0]}))));
        const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a[1], b[1], c[1]}))));
        const int y1 = std::min(h - 1, static_cast<int>(std::ceil(std::max({a[1], b[1], c[1]}))));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const double px = x + 0.5, py = y + 0.5;
                const double wa = ((b[0] - px) * (c[1] - py) - (b[1] - py) * (c[0] - px)) / area;
                const double wb = ((c[0] - px) * (a[1] - py) - (c[1] - py) * (a[0] - px)) / area;
                const double wc = 1 - wa - wb;
                if (wa < -1e-9 || wb < -1e-9 || wc < -1e-9) continue;
                const double z = wa * a[2] + wb * b[2] + wc * c[2];
                const size_t k = static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x);
                if (z >= zbuf[k]) continue;
                zbuf[k] = z;
                // Distance to the nearest edge in pixels: barycentric times twice the area over the edge.
                const double d = std::min({wa * std::abs(area) / std::max(la, 1e-12), wb * std::abs(area) / std::max(lb, 1e-12),
                                           wc * std::abs(area) / std::max(lc, 1e-12)});
                const double edge = d < 0.6 ? 0.25 : 1;
                rgb[3 * k] = static_cast<unsigned char>(255 * std::clamp(colour.r * edge, 0.0, 1.0));
                rgb[3 * k + 1] = static_cast<unsigned char>(255 * std::clamp(colour.g * edge, 0.0, 1.0));
                rgb[3 * k + 2] = static_cast<unsigned char>(255 * std::clamp(colour.b * edge, 0.0, 1.0));
            }
    }
    return encode_png(rgb, w, h);
}

MeshData focused(const MeshData& m, const Focus& f) {
    MeshData out;
    std::vector<int64_t> renumber(m.nodes.size(), -1);
    auto near = [&](int64_t n) {
        const auto& p = m.nodes[static_cast<size_t>(n)].p;
        const double dx = p[0] - f.centre[0], dy = p[1] - f.centre[1], dz = p[2] - f.centre[2];
        return dx * dx + dy * dy + dz * dz <= f.radius * f.radius;
    };
    for (const auto& t : m.triangles) {
        if (!near(t.nodes[0]) && !near(t.nodes[1]) && !near(t.nodes[2])) continue;
        capmesh_triangle kept = t;
        for (auto& n : kept.nodes) {
            auto& id = renumber[static_cast<size_t>(n)];
            if (id < 0) {
                id = static_cast<int64_t>(out.nodes.size());
                out.nodes.push_back(m.nodes[static_cast<size_t>(n)]);
                out.nodes.back().id = id;
            }
            n = id;
        }
        out.triangles.push_back(kept);
    }
    return out;
}

std::string render_uv_svg(const std::vector<std::array<double, 6>>& all, const std::vector<double>& all_gamma,
                          const std::string& title, const Picture& pic, const UvWindow* window) {
    std::vector<std::array<double, 6>> tris;
    std::vector<double> gamma;
    for (size_t i = 0; i < all.size(); ++i) {
        bool inside = !window;
        for (int c = 0; c < 3 && !inside; ++c)
            inside = all[i][2 * c] >= (*window)[0] && all[i][2 * c] <= (*window)[1] && all[i][2 * c + 1] >= (*window)[2] &&
                     all[i][2 * c + 1] <= (*window)[3];
        if (!inside) continue;
        tris.push_back(all[i]);
        gamma.push_back(i < all_gamma.size() ? all_gamma[i] : 1);
    }
    double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
    if (window) {
        u0 = (*window)[0], u1 = (*window)[1], v0 = (*window)[2], v1 = (*window)[3];
    } else {
        for (const auto& t : tris)
            for (int c = 0; c < 3; ++c)
                u0 = std::min(u0, t[2 * c]), u1 = std::max(u1, t[2 * c]), v0 = std::min(v0, t[2 * c + 1]), v1 = std::max(v1, t[2 * c + 1]);
    }
    const double margin = 40;
    // Each axis scaled on its own: the parametric box fills the picture.
    const double sx = (pic.width - 2 * margin) / std::max(u1 - u0, 1e-300), sy = (pic.height - 2 * margin) / std::max(v1 - v0, 1e-300);
    std::string s = svg_header(pic);
    s += "<text x=\"10\" y=\"20\" font-family=\"sans-serif\" font-size=\"14\">" + title + "</text>\n";
    // A window clips what reaches past it.
    if (window)
        s += "<clipPath id=\"window\"><rect x=\"" + std::to_string(margin) + "\" y=\"" + std::to_string(margin) +
             "\" width=\"" + std::to_string(pic.width - 2 * margin) + "\" height=\"" + std::to_string(pic.height - 2 * margin) +
             "\"/></clipPath>\n";
    s += std::string("<g stroke=\"#202020\" stroke-width=\"0.5\" stroke-linejoin=\"round\"") +
         (window ? " clip-path=\"url(#window)\"" : "") + ">\n";
    char buffer[160];
    for (size_t i = 0; i < tris.size(); ++i) {
        s += "<polygon points=\"";
        for (int c = 0; c < 3; ++c) {
            std::snprintf(buffer, sizeof buffer, "%.1f,%.1f ", margin + sx * (tris[i][2 * c] - u0),
                          pic.height - margin - sy * (tris[i][2 * c + 1] - v0));
            s += buffer;
        }
        s += "\" fill=\"" + hex(quality_colour(i < gamma.size() ? gamma[i] : 1)) + "\"/>\n";
    }
    std::snprintf(buffer, sizeof buffer, "u %.4g .. %.4g, v %.4g .. %.4g", u0, u1, v0, v1);
    s += "</g>\n<text x=\"10\" y=\"" + std::to_string(pic.height - 10) + "\" font-family=\"sans-serif\" font-size=\"12\">" +
         buffer + "</text>\n" + legend(pic) + "</svg>\n";
    return s;
}

std::string render_picture(const MeshData& mesh, const std::string& path, const Focus* focus) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".svg" && ext != ".png") throw std::invalid_argument(path + ": a picture is .svg or .png");
    MeshData part;
    if (focus) {
        part = focused(mesh, *focus);
        if (part.triangles.empty()) {
            char where[160];
            std::snprintf(where, sizeof where, "no triangle has a node within %.6g of (%.6g, %.6g, %.6g)", focus->radius,
                          focus->centre[0], focus->centre[1], focus->centre[2]);
            throw std::invalid_argument(path + ": --zoom: " + where);
        }
    }
    const MeshData& shown = focus ? part : mesh;
    return ext == ".svg" ? render_svg(shown) : render_png(shown);
}

}  // namespace capmesh::host
