#include "primitives.h"

#include "model_builder.h"
#include "surface_cut.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>

namespace capmesh::nurbs {

namespace {

constexpr double kPi = 3.14159265358979323846;
const double kS = std::sqrt(0.5);

// A planar section as homogeneous 2D poles (x, y, weight) with its knots.
struct Profile {
    std::vector<Vec2> poles;
    std::vector<double> weights;
    KnotVector knots;
};

// The exact full unit circle: 9 poles, degree 2, u in [0, 1].
Profile unit_circle() {
    Profile c;
    c.poles = {{{1, 0}}, {{1, 1}}, {{0, 1}}, {{-1, 1}}, {{-1, 0}}, {{-1, -1}}, {{0, -1}}, {{1, -1}}, {{1, 0}}};
    c.weights = {1, kS, 1, kS, 1, kS, 1, kS, 1};
    c.knots = KnotVector(2, {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1}, 9, false);
    return c;
}

// A circular arc of angle `sweep` (<= pi/2) from angle 0, as one degree-2 span.
Profile quarter_arc(double sweep) {
    Profile c;
    const double w = std::cos(sweep / 2), r = 1 / w;
    c.poles = {{{1, 0}}, {{r * std::cos(sweep / 2), r * std::sin(sweep / 2)}}, {{std::cos(sweep), std::sin(sweep)}}};
    c.weights = {1, w, 1};
    c.knots = KnotVector(2, {0, 0, 0, 1, 1, 1}, 3, false);
    return c;
}

// Surface of revolution: `meridian` gives (rho, z) poles (v direction); the
// circle (u direction) turns it about the z axis. Tensor product of the two
// rational curves, so it is exact.
NurbsSurface revolve(const Profile& circle, const Profile& meridian) {
    std::vector<Vec3> poles;
    std::vector<double> weights;
    for (size_t i = 0; i < circle.poles.size(); ++i)
        for (size_t j = 0; j < meridian.poles.size(); ++j) {
            const Vec2 c = circle.poles[i], m = meridian.poles[j];
            poles.push_back({{c[0] * m[0], c[1] * m[0], m[1]}});
            weights.push_back(circle.weights[i] * (meridian.weights.empty() ? 1.0 : meridian.weights[j]));
        }
    return NurbsSurface(circle.knots, meridian.knots, std::move(poles), std::move(weights));
}

// Applies f to every pole of a surface (an affine map keeps it exact).
NurbsSurface transformed(const NurbsSurface& s, const std::function<Vec3(const Vec3&)>& f) {
    std::vector<Vec3> poles;
    for (const auto& p : s.poles()) poles.push_back(f(p));
    return NurbsSurface(s.u_knots(), s.v_knots(), std::move(poles), s.weights());
}

// Parameters with defaults; unknown names and bad values are refused.
struct Params {
    const std::string& kind;
    std::map<std::string, double> values;
    Params(const std::string& k, const std::vector<std::pair<std::string, double>>& defaults, const nlohmann::json& given)
        : kind(k) {
        for (const auto& [name, value] : defaults) values[name] = value;
        if (given.is_null()) return;
        if (!given.is_object()) throw std::invalid_argument("the parameters of a primitive are a JSON object");
        for (const auto& [name, value] : given.items()) {
            if (!values.count(name)) {
                std::string known;
                for (const auto& [n, v] : defaults) known += (known.empty() ? "" : ", ") + n;
                throw std::invalid_argument("'" + kind + "' has no parameter '" + name + "' (it has: " + known + ")");
            }
            if (!value.is_number() || !std::isfinite(value.get<double>()))
                throw std::invalid_argument("parameter '" + name + "' of '" + kind + "' must be a finite number");
            values[name] = value.get<double>();
        }
    }
    double positive(const std::string& name) const {
        const double x = values.at(name);
        if (!(x > 0)) throw std::invalid_argument("parameter '" + name + "' of '" + kind + "' must be positive");
        return x;
    }
    double get(const std::string& name) const { return values.at(name); }
};

Model make_cone(const Params& p) {
    const double r = p.positive("radius"), h = p.positive("height");
    // Meridian: a line from the base circle (rho = r, z = 0) to the apex (rho = 0, z = h).
    Profile line{{{{r, 0}}, {{0, h}}}, {}, KnotVector(1, {0, 0, 1, 1}, 2, false)};
    ModelBuilder b;
    const std::string sides[4] = {"base", "seam", "apex", "seam"};
    b.patch_face(revolve(unit_circle(), line), 1, "cone", sides);
    return b.finish();
}

Model make_sphere(const Params& p) {
    const double r = p.positive("radius");
    // Meridian: half circle from the south pole to the north pole.
    Profile half{{{{0, -r}}, {{r, -r}}, {{r, 0}}, {{r, r}}, {{0, r}}},
                 {1, kS, 1, kS, 1},
                 KnotVector(2, {0, 0, 0, 0.5, 0.5, 1, 1, 1}, 5, false)};
    ModelBuilder b;
    const std::string sides[4] = {"south_pole", "seam", "north_pole", "seam"};
    b.patch_face(revolve(unit_circle(), half), 1, "sphere", sides);
    return b.finish();
}

Model make_octant(const Params& p) {
    const double r = p.positive("radius");
    // Quarter meridian from the equator up to the pole: degree 2, one rational span.
    Profile meridian = quarter_arc(kPi / 2);
    for (auto& q : meridian.poles) q = q * r;
    const Profile longitude = quarter_arc(kPi / 2);
    ModelBuilder b;
    const std::string sides[4] = {"equator", "meridian_y", "pole", "meridian_x"};
    b.patch_face(revolve(longitude, meridian), 1, "octant", sides);
    return b.finish();
}

Model make_triangle(const Params& p) {
    const double size = p.positive("size"), bulge = p.get("bulge");
    // A bicubic patch with the whole u = 0 row of poles at the apex A: a
    // three-sided surface A, B, C with a smooth bulge.
    const Vec3 A{{0, 0, 0}}, B{{size, 0, 0}}, C{{0.5 * size, 0.8660254037844386 * size, 0}};
    std::vector<Vec3> poles;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const double a = i / 3.0, t = j / 3.0;
            Vec3 q = A + ((B - A) * (1 - t) + (C - A) * t) * a;
            const bool interior = i > 0 && i < 3 && j > 0 && j < 3;
            q[2] = (interior ? 1.0 : (i > 0 && i < 3) || (i == 3 && j > 0 && j < 3) ? 0.4 : 0.0) * bulge * size;
            poles.push_back(q);
        }
    NurbsSurface s(clamped_uniform(3, 4), clamped_uniform(3, 4), poles);
    ModelBuilder b;
    const std::string sides[4] = {"side_ab", "side_bc", "side_ac", "apex"};
    b.patch_face(s, 1, "triangle", sides);
    return b.finish();
}

Model make_cylinder(const Params& p) {
    const double r = p.positive("radius"), h = p.positive("height");
    Profile line{{{{r, 0}}, {{r, h}}}, {}, KnotVector(1, {0, 0, 1, 1}, 2, false)};
    ModelBuilder b;
    const std::string sides[4] = {"bottom", "seam", "top", "seam"};
    b.patch_face(revolve(unit_circle(), line), 1, "cylinder", sides);
    return b.finish();
}

Model make_torus(const Params& p) {
    const double R = p.positive("major_radius"), r = p.positive("minor_radius");
    if (!(r < R)) throw std::invalid_argument("parameter 'minor_radius' of 'torus' must be smaller than 'major_radius'");
    Profile tube = unit_circle();
    for (auto& q : tube.poles) q = Vec2{{R + r * q[0], r * q[1]}};
    ModelBuilder b;
    const std::string sides[4] = {"seam_outer_circle", "seam_tube", "seam_outer_circle", "seam_tube"};
    b.patch_face(revolve(unit_circle(), tube), 1, "torus", sides);
    return b.finish();
}

Model make_plane(const Params& p) {
    const double L = p.positive("length"), W = p.positive("width"), hr = p.positive("hole_radius");
    if (!(2 * hr < std::min(L, W))) throw std::invalid_argument("the hole of 'plane' must fit inside it");
    // S(u, v) = (u, v, 0) on [0, L] x [0, W]: the pcurve of a 3D curve in the
    // plane is the same curve in 2D.
    NurbsSurface s(KnotVector(1, {0, 0, L, L}, 2, false), KnotVector(1, {0, 0, W, W}, 2, false),
                   {{{0, 0, 0}}, {{0, W, 0}}, {{L, 0, 0}}, {{L, W, 0}}});
    ModelBuilder b;
    // Outer loop: the four sides of the rectangle.
    const Vec2 corner[4] = {{{0, 0}}, {{L, 0}}, {{L, W}}, {{0, W}}};
    std::vector<ModelBuilder::Use> outer;
    const char* names[4] = {"side_y0", "side_xL", "side_yW", "side_x0"};
    for (int k = 0; k < 4; ++k) {
        const Vec2 a = corner[k], c = corner[(k + 1) % 4];
        const Curve3 line(KnotVector(1, {0, 0, 1, 1}, 2, false), {{{a[0], a[1], 0}}, {{c[0], c[1], 0}}});
        outer.push_back({b.edge(line, names[k]), 1, line_pcurve(a, c, 0, 1)});
    }
    // Inner loop: a circular hole in the middle, walked clockwise.
    const Profile circle = unit_circle();
    std::vector<Vec3> p3;
    std::vector<Vec2> p2;
    for (const auto& q : circle.poles) {
        const Vec2 uv{{0.5 * L + hr * q[0], 0.5 * W + hr * q[1]}};
        p2.push_back(uv);
        p3.push_back({{uv[0], uv[1], 0}});
    }
    const int hole = b.edge(Curve3(circle.knots, p3, circle.weights), "hole");
    std::vector<ModelBuilder::Use> inner{{hole, -1, Curve2(circle.knots, p2, circle.weights)}};
    b.face(s, 1, {outer, inner}, "plane");
    return b.finish();
}

// An airfoil-like closed section with a sharp trailing edge at x = 1 and the
// leading edge at x = 0, walked TE -> lower side -> LE -> upper side -> TE.
std::vector<Vec2> blade_section(double thickness) {
    const double t = thickness;
    return {{{1, 0}},       {{0.7, -0.35 * t}}, {{0.3, -0.5 * t}}, {{0, -0.35 * t}}, {{-0.02, 0}},
            {{0, 0.45 * t}}, {{0.3, 0.75 * t}},  {{0.7, 0.5 * t}},  {{1, 0}}};
}

Model make_blade(const Params& p) {
    const double span = p.positive("span"), chord = p.positive("chord"), root = p.get("root_radius");
    const double twist = p.get("twist_deg") * kPi / 180, thickness = p.positive("thickness");
    // u: around the section (closed through the trailing edge), v: span. The
    // last station has zero chord: the whole v = 1 column is the tip point.
    const std::vector<Vec2> section = blade_section(thickness);
    const int nu = static_cast<int>(section.size()), nv = 6;
    std::vector<Vec3> poles;
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const double s = j / double(nv - 1);
            // Chord tapers to zero like an ellipse; the blade twists along the span.
            const double c = chord * std::sqrt(std::max(0.0, 1 - s * s * s)) * (j == nv - 1 ? 0 : 1);
            const double angle = twist * (1 - s) + 0.15 * twist * s;
            const double x = (section[static_cast<size_t>(i)][0] - 0.35) * c;
            const double y = section[static_cast<size_t>(i)][1] * c;
            poles.push_back({{x * std::cos(angle) - y * std::sin(angle), x * std::sin(angle) + y * std::cos(angle),
                              root + span * s}});
        }
    NurbsSurface s(clamped_uniform(3, nu), clamped_uniform(3, nv), poles);
    ModelBuilder b;
    // The section runs clockwise seen from the tip, so du x dv points inwards.
    const std::string sides[4] = {"root", "trailing_edge", "tip", "trailing_edge"};
    b.patch_face(s, -1, "blade", sides);
    return b.finish();
}

// The fuselage a lifting surface is joined to: the cylindrical midbody
// (radius R about the x axis), the only fuselage face its root crosses.
struct Body {
    const NurbsSurface& surface;
    double radius;
    double x0, x1;  // the face's extent along the axis
};

// One lifting surface of the fighter: an upper and a lower face sharing the
// leading and trailing edges, both collapsing to the tip point, and cut where
// they enter the fuselage: each root is an intersection curve, one edge with
// a pcurve on the lifting face and one on the fuselage, and the two root
// edges bound the hole the surface leaves in the fuselage (returned, to be an
// inner loop there). Spanwise the surface is one cubic span: the root inside
// the fuselage, mid-span, a small tip section, and the tip point. The tip
// section stands a little inboard of the tip and straddles it chordwise, so
// the leading and trailing edges close on the tip at about 120 degrees in
// plan: a rounded tip whose v = 1 side collapses to a point with a tangent
// plane (as a real tip), not a planform needle that no mesh can cover without
// a triangle as sharp as its corner.
std::vector<ModelBuilder::Use> add_wing(ModelBuilder& b, const Body& body, const std::string& name, const Vec3& root_le,
                                        const Vec3& tip, double root_chord, double tip_chord_fraction,
                                        const Vec3& thickness_dir, double thickness) {
    const int nv = 4;
    const Vec3 span = tip - root_le;
    const Vec3 along = span * (1 / norm(span));
    const Vec3 chord{{1, 0, 0}};
    const double tip_chord = tip_chord_fraction * root_chord;
    // Where each spanwise station's leading edge is, and its chord.
    const Vec3 station_le[nv] = {root_le, root_le + span * 0.45,
                                 tip - chord * (0.5 * tip_chord) - along * (0.5 * tip_chord * std::tan(M_PI / 6)), tip};
    const double station_chord[nv] = {root_chord, 0.55 * root_chord, tip_chord, 0};
    const double upper[4][2] = {{0, 0}, {0, 0.8}, {0.35, 1.0}, {1, 0}};
    NurbsSurface faces[2];
    for (int side = 0; side < 2; ++side) {
        std::vector<Vec3> poles;
        const double sign = side == 0 ? 1 : -1;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < nv; ++j) {
                const double c = station_chord[j];
                poles.push_back(station_le[j] + chord * (upper[i][0] * c) + thickness_dir * (sign * upper[i][1] * thickness * c));
            }
        faces[side] = NurbsSurface(clamped_uniform(3, 4), clamped_uniform(3, nv), poles);
    }
    const double R = body.radius;
    const auto inside = [R](const Vec3& p) { return std::hypot(p[1], p[2]) - R; };
    const NurbsSurface& fs = body.surface;
    const ParamBox box{fs.u_knots().start(), fs.u_knots().end(), fs.v_knots().start(), fs.v_knots().end(), true, false};
    std::vector<ModelBuilder::Use> hole;
    double hole_area = 0;
    for (int side = 0; side < 2; ++side) {
        const std::string face_name = name + (side == 0 ? "_upper" : "_lower");
        SurfaceCut cut;
        try {
            cut = cut_surface(faces[side], inside, fs, box, b.model().tolerance);
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument("the fighter's " + face_name + " cannot be joined to the fuselage: " + e.what());
        }
        for (const auto& q : cut.curve.poles())
            if (q[0] < body.x0 || q[0] > body.x1)
                throw std::invalid_argument("the fighter's " + face_name + " meets the fuselage outside its cylindrical midbody");
        // Orient each face away from the other one.
        const SurfaceDerivatives d = faces[side].evaluate(0.5, 0.6, 1);
        const Vec3 away = d.p - faces[1 - side].point(0.5, 0.6);
        const int sense = dot(cross(d.du, d.dv), away) > 0 ? 1 : -1;
        // The face's loop, counter-clockwise in (u, v): the root cut from the
        // leading to the trailing edge, the trailing edge out to the tip, the
        // collapsed tip, the leading edge back in.
        const int root = b.edge(cut.curve, face_name + "_root");
        const Curve3 te = side_curve(faces[side], kUMax), le = side_curve(faces[side], kUMin);
        const int te_edge = b.edge(te, cut.v_end, te.end(), name + "_trailing_edge");
        const int le_edge = b.edge(le, cut.v_start, le.end(), name + "_leading_edge");
        const int tip_edge = b.degenerate_edge(tip, 0, 1, face_name + "_tip");
        std::vector<ModelBuilder::Use> loop{
            {root, 1, cut.on_surface},
            {te_edge, 1, line_pcurve({{1, cut.v_end}}, {{1, 1}}, cut.v_end, te.end())},
            {tip_edge, -1, line_pcurve({{0, 1}}, {{1, 1}}, 0, 1)},
            {le_edge, -1, line_pcurve({{0, cut.v_start}}, {{0, 1}}, cut.v_start, le.end())}};
        b.face(faces[side], sense, {loop}, face_name);
        // In the fuselage the root runs leading to trailing edge on the upper
        // face, back on the lower one.
        hole.push_back({root, side == 0 ? 1 : -1, cut.on_body});
        const auto& poles = cut.on_body.poles();
        for (size_t k = 0; k + 1 < poles.size(); ++k)
            hole_area += (side == 0 ? 1 : -1) * (poles[k][0] * poles[k + 1][1] - poles[k + 1][0] * poles[k][1]);
    }
    // A hole is walked clockwise in the fuselage's (u, v), against its outer loop.
    if (hole_area > 0) {
        std::swap(hole[0], hole[1]);
        for (auto& use : hole) use.sense = -use.sense;
    }
    return hole;
}

// The fighter's lifting surfaces, before they are cut: root inside the
// fuselage (half its radius from the axis), tip outside.
struct LiftingSurface {
    std::string name;
    Vec3 root_le, tip;
    double root_chord, tip_chord_fraction;
    Vec3 thickness_dir;
    double thickness;
};

Model make_fighter(const Params& p) {
    const double L = p.positive("length"), R = p.positive("fuselage_radius"), span = p.positive("wing_span");
    // The ranges where every root fits in the fuselage and every tip stands
    // clear of it; outside them the parts would not join into one solid.
    if (!(L >= 8 * R && L <= 30 * R))
        throw std::invalid_argument("the fighter's length must be 8 to 30 times its fuselage_radius");
    if (!(span >= 5 * R)) throw std::invalid_argument("the fighter's wing_span must be at least 5 times its fuselage_radius");
    // Fuselage along x, a body of revolution in three faces: the nose (a pole
    // at x = 0), the cylindrical midbody that carries the wings, stabilizers
    // and fin, and the tail (a pole at x = L).
    const double x1 = 0.3 * L;
    const double half = 0.5 * span, exposed = half - R;  // a wing's span outside the fuselage
    const Vec3 up{{0, 0, 1}}, side{{0, 1, 0}};
    const std::vector<LiftingSurface> surfaces = {
        {"wing_right", {{0.36 * L, 0.5 * R, 0}}, {{0.70 * L, half, 0}}, 0.34 * L, 0.4, up, 0.06},
        {"wing_left", {{0.36 * L, -0.5 * R, 0}}, {{0.70 * L, -half, 0}}, 0.34 * L, 0.4, up, 0.06},
        {"stabilizer_right", {{0.76 * L, 0.5 * R, 0}}, {{0.93 * L, R + 0.3 * exposed, 0}}, 0.12 * L, 0.4, up, 0.05},
        {"stabilizer_left", {{0.76 * L, -0.5 * R, 0}}, {{0.93 * L, -R - 0.3 * exposed, 0}}, 0.12 * L, 0.4, up, 0.05},
        {"fin", {{0.74 * L, 0, 0.5 * R}}, {{0.95 * L, 0, R + 0.55 * exposed}}, 0.14 * L, 0.4, side, 0.05},
    };
    Profile nose{{{{0, 0}}, {{0.45 * R, 0}}, {{R, 0.15 * L}}, {{R, x1}}}, {}, clamped_uniform(3, 4)};
    // revolve() turns about z; turn about x instead, with the seam at the
    // bottom (-z), away from every root.
    auto about_x = [](const Vec3& q) { return Vec3{{q[2], q[1], -q[0]}}; };
    auto midbody_to = [&](double x2) {
        return transformed(revolve(unit_circle(), Profile{{{{R, x1}}, {{R, x2}}}, {}, clamped_uniform(1, 2)}), about_x);
    };
    // The midbody ends behind the last root: cut once against a midbody to
    // the tail to find where, then against the real one.
    double last = x1;
    {
        ModelBuilder trial(1e-8 * L);
        const NurbsSurface reach = midbody_to(L);
        for (const auto& w : surfaces)
            for (const auto& use : add_wing(trial, Body{reach, R, x1, L}, w.name, w.root_le, w.tip, w.root_chord,
                                            w.tip_chord_fraction, w.thickness_dir, w.thickness))
                for (const auto& q : trial.model().edges[static_cast<size_t>(use.edge)].curve->poles())
                    last = std::max(last, q[0]);
    }
    const double x2 = std::min(last + 0.02 * L, 0.97 * L);
    Profile tail{{{{R, x2}}, {{R, x2 + 0.6 * (L - x2)}}, {{0.45 * R, L}}, {{0, L}}}, {}, clamped_uniform(3, 4)};
    ModelBuilder b(1e-8 * L);
    const NurbsSurface midbody = midbody_to(x2);
    const Body body{midbody, R, x1, x2};
    // Wings, horizontal stabilizers and the fin, each with a singular tip.
    std::vector<std::vector<ModelBuilder::Use>> mid_loops(1);  // the outer loop, made below
    for (const auto& w : surfaces)
        mid_loops.push_back(add_wing(b, body, w.name, w.root_le, w.tip, w.root_chord, w.tip_chord_fraction, w.thickness_dir,
                                     w.thickness));
    const std::string nose_sides[4] = {"nose", "fuselage_nose_seam", "fuselage_nose_joint", "fuselage_nose_seam"};
    const std::string mid_sides[4] = {"fuselage_nose_joint", "fuselage_mid_seam", "fuselage_tail_joint", "fuselage_mid_seam"};
    const std::string tail_sides[4] = {"fuselage_tail_joint", "fuselage_tail_seam", "tail", "fuselage_tail_seam"};
    b.patch_face(transformed(revolve(unit_circle(), nose), about_x), 1, "fuselage_nose", nose_sides);
    mid_loops[0] = b.patch_loop(midbody, mid_sides);
    b.face(midbody, 1, mid_loops, "fuselage_mid");
    b.patch_face(transformed(revolve(unit_circle(), tail), about_x), 1, "fuselage_tail", tail_sides);
    return b.finish();
}

struct Entry {
    PrimitiveInfo info;
    Model (*make)(const Params&);
};

const std::vector<Entry>& entries() {
    static const std::vector<Entry> list = {
        {{"cone", "rational circle times a line, the top row collapsed to the apex", {{"radius", 1}, {"height", 2}}},
         make_cone},
        {{"sphere", "full sphere, two collapsed pole rows and a seam", {{"radius", 1}}}, make_sphere},
        {{"octant", "sphere octant, one degree-2 rational patch with a collapsed pole", {{"radius", 1}}}, make_octant},
        {{"triangle", "three-sided bicubic patch, one side collapsed", {{"size", 1}, {"bulge", 0.2}}}, make_triangle},
        {{"blade",
          "twisted propeller blade wrapped over its trailing edge (seam), tip collapsed to a point",
          {{"span", 1}, {"chord", 0.3}, {"root_radius", 0.15}, {"twist_deg", 50}, {"thickness", 0.12}}},
         make_blade},
        {{"cylinder", "open cylinder with a seam", {{"radius", 1}, {"height", 2}}}, make_cylinder},
        {{"torus", "torus, seams in both directions", {{"major_radius", 1}, {"minor_radius", 0.3}}}, make_torus},
        {{"plane", "trimmed plane: a rectangle with a circular hole", {{"length", 2}, {"width", 1}, {"hole_radius", 0.25}}},
         make_plane},
        {{"fighter",
          "generic fighter: a closed solid, the wings, stabilizers and fin cut where they enter the fuselage, nose and tail poles, singular tips",
          {{"length", 10}, {"fuselage_radius", 0.6}, {"wing_span", 7}}},
         make_fighter},
    };
    return list;
}

}  // namespace

const std::vector<PrimitiveInfo>& primitive_catalog() {
    static const std::vector<PrimitiveInfo> catalog = [] {
        std::vector<PrimitiveInfo> c;
        for (const auto& e : entries()) c.push_back(e.info);
        return c;
    }();
    return catalog;
}

Model make_primitive(const std::string& kind, const nlohmann::json& params) {
    for (const auto& e : entries())
        if (e.info.kind == kind) return e.make(Params(kind, e.info.parameters, params));
    std::string known;
    for (const auto& e : entries()) known += (known.empty() ? "" : ", ") + e.info.kind;
    throw std::invalid_argument("unknown primitive '" + kind + "' (known: " + known + ")");
}

}  // namespace capmesh::nurbs
