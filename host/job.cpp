#include "job.h"

#include "exit_codes.h"
#include "job_schema.h"
#include "json_schema_check.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace capmesh::host {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Control characters (a path with a newline in it) written as escapes, so
// every message stays one line.
std::string one_line(const std::string& text) {
    std::string out;
    for (const unsigned char c : text) {
        if (c >= 0x20 && c != 0x7f) {
            out += static_cast<char>(c);
            continue;
        }
        char escape[8];
        std::snprintf(escape, sizeof escape, c == '\n' ? "\\n" : c == '\t' ? "\\t" : "\\x%02x", c);
        out += escape;
    }
    return out;
}

[[noreturn]] void fail(const std::string& job, const std::string& pointer, const std::string& what,
                       int code = kExitBadInput) {
    throw JobError(code, one_line(job + ": " + (pointer.empty() ? "" : pointer + ": ") + what));
}

std::string read_text(const std::string& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) fail(path, "", "no such job file");
    if (fs::is_directory(path, ec)) fail(path, "", "is a directory, not a job file");
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, "", "cannot open the job file (permission denied?)");
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

// "line L, column C" of the byte at `offset` (0-based).
std::string line_column(const std::string& text, size_t offset) {
    size_t line = 1, column = 1;
    for (size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') ++line, column = 1;
        else ++column;
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

json parse_json(const std::string& text, const std::string& path) {
    try {
        return json::parse(text);
    } catch (const json::parse_error& e) {
        // Where parsing stopped.
        std::string why = e.what();
        if (const auto colon = why.rfind(": "); colon != std::string::npos) why = why.substr(colon + 2);
        fail(path, "", "not valid JSON at " + line_column(text, e.byte == 0 ? 0 : e.byte - 1) + ": " + why);
    } catch (const json::out_of_range& e) {
        // A number too large for a double (1e999): nlohmann names the token.
        const std::string what = e.what();
        const auto a = what.find('\''), b = what.rfind('\'');
        if (a == std::string::npos || b <= a) fail(path, "", "not valid JSON: a number is out of range");
        const std::string token = what.substr(a + 1, b - a - 1);
        const auto at = text.find(token);
        fail(path, "", "not valid JSON at " + line_column(text, at == std::string::npos ? 0 : at) + ": the number " +
                           token + " is too large");
    }
}

std::string relative_to(const fs::path& job_dir, const std::string& p) {
    const fs::path path(p);
    return (path.is_absolute() ? path : job_dir / path).lexically_normal().string();
}

std::string lower_extension(const std::string& p) {
    std::string ext = fs::path(p).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// What the schema cannot say about a job's sizes block.
void check_sizes(const std::string& job, const json& sizes) {
    if (sizes.contains("min") && sizes.contains("max") && sizes["min"].get<double>() > sizes["max"].get<double>())
        fail(job, "/sizes/min", "is larger than /sizes/max");
    if (sizes.contains("boxes"))
        for (size_t i = 0; i < sizes["boxes"].size(); ++i)
            for (int c = 0; c < 3; ++c)
                if (sizes["boxes"][i]["min"][c].get<double>() > sizes["boxes"][i]["max"][c].get<double>())
                    fail(job, "/sizes/boxes/" + std::to_string(i) + "/min/" + std::to_string(c), "is larger than the box's max");
}

}  // namespace

Job load_job(const std::string& path, const PluginRegistry& registry) {
    return load_job_text(read_text(path), path, registry);
}

Job load_job_text(const std::string& text, const std::string& path, const PluginRegistry& registry) {
    const json j = parse_json(text, path);
    static const json schema = json::parse(kJobSchema);
    if (auto e = check_against_schema(j, schema)) fail(path, e->pointer.empty() ? "/" : e->pointer, e->message);
    const fs::path dir = fs::absolute(path).parent_path();
    Job job;
    MeshRun& r = job.run;
    r.source = path;

    // The model and its kernel.
    const json& model = j.at("model");
    r.model = relative_to(dir, model.at("path").get<std::string>());
    std::error_code ec;
    if (!fs::exists(r.model, ec)) fail(path, "/model/path", r.model + ": no such file");
    if (model.contains("kernel")) {
        r.kernel = model.at("kernel").get<std::string>();
        if (!registry.find(r.kernel, CAPMESH_PLUGIN_KERNEL))
            fail(path, "/model/kernel", "no kernel plugin '" + r.kernel + "' is loaded (see capmesh plugins)", kExitPluginError);
    } else {
        std::string ext = lower_extension(r.model);
        if (!ext.empty()) ext.erase(0, 1);
        if (!registry.kernel_for_extension(ext))
            fail(path, "/model/path", "no loaded kernel reads '." + ext + "' files (name one in /model/kernel)", kExitPluginError);
    }
    if (model.contains("options")) r.kernel_options = model.at("options").dump();

    // The mesher and its parameters, with the sizes merged in.
    if (j.contains("mesher") && j["mesher"].contains("plugin")) r.mesher = j["mesher"]["plugin"].get<std::string>();
    const LoadedPlugin* mesher = registry.find(r.mesher, CAPMESH_PLUGIN_MESHER);
    if (!mesher)
        fail(path, "/mesher/plugin", "no mesher plugin '" + r.mesher + "' is loaded (see capmesh plugins)", kExitPluginError);
    if (j.contains("mesher") && j["mesher"].contains("parameters")) r.parameters = j["mesher"]["parameters"];
    const json plugin_schema = json::parse(mesher->mesher->parameter_schema(), nullptr, false);
    if (!plugin_schema.is_discarded())
        if (auto e = check_against_schema(r.parameters, plugin_schema, "/mesher/parameters"))
            fail(path, e->pointer, e->message + " (as " + mesher->descriptor->name + "'s parameter schema says)");
    if (j.contains("sizes")) {
        check_sizes(path, j["sizes"]);
        r.sizes = j["sizes"];
        r.min_size = j["sizes"].value("min", 0.0);
    }
    // The job's singularities block goes to the mesher as its `singularities`
    // parameter (api/README.md); a mesher whose schema lacks it does not take it.
    if (j.contains("singularities")) {
        if (r.parameters.contains("singularities"))
            fail(path, "/singularities", "also given as /mesher/parameters/singularities; give it once");
        r.parameters["singularities"] = j["singularities"];
        if (!plugin_schema.is_discarded())
            if (auto e = check_against_schema(r.parameters, plugin_schema, "/mesher/parameters"))
                fail(path, "/singularities", "the mesher '" + std::string(mesher->descriptor->name) +
                                                 "' does not take these singularity options: " + e->pointer + ": " + e->message);
    }

    // Outputs: format by name or extension, folder present, never the input, never twice.
    std::set<std::string> seen;
    const json& outputs = j.at("outputs");
    for (size_t i = 0; i < outputs.size(); ++i) {
        const std::string at = "/outputs/" + std::to_string(i);
        const std::string out = relative_to(dir, outputs[i].at("path").get<std::string>());
        std::string format = outputs[i].value("format", "");
        if (format.empty()) format = lower_extension(out) == ".json" ? "report" : "";
        if (format.empty() && (lower_extension(out) == ".svg" || lower_extension(out) == ".png")) format = "picture";
        if (!fs::is_directory(fs::path(out).parent_path(), ec))
            fail(path, at + "/path", "the folder " + fs::path(out).parent_path().string() + " does not exist");
        if (fs::exists(out, ec) && fs::equivalent(out, r.model, ec)) fail(path, at + "/path", "is the input model");
        if (!seen.insert(out).second) fail(path, at + "/path", out + " is written twice");
        if (format == "picture") {
            if (lower_extension(out) != ".svg" && lower_extension(out) != ".png")
                fail(path, at + "/path", "a picture is .svg or .png");
            r.pictures.push_back(out);
            continue;
        }
        if (format == "report") {
            if (!r.report.empty()) fail(path, at, "a second report; one job writes one report");
            r.report = out;
            continue;
        }
        const auto f = format.empty() ? format_from_extension(out) : format_from_name(format);
        if (!f)
            fail(path, at + "/path", "cannot tell the format from the extension (.msh, .vtu, .stl, .obj, .json, .svg, .png); give \"format\"");
        const bool parametric = outputs[i].value("parametric", false);
        if (parametric && *f != MeshFormat::msh41 && *f != MeshFormat::msh41_binary)
            fail(path, at + "/parametric", std::string("only MSH 4.1 carries parametric coordinates, not ") + format_name(*f));
        r.outputs.push_back({out, *f, parametric});
    }
    r.threads = j.value("threads", 1);
    if (j.contains("limits")) {
        r.max_triangles = j["limits"].value("max_triangles", r.max_triangles);
        r.time_limit_s = j["limits"].value("time_seconds", 0.0);
        r.isolate = j["limits"].value("isolate", false);
        r.strict = j["limits"].value("strict", false);
    }
    job.log_level = j.value("log_level", "");
    return job;
}

}  // namespace capmesh::host
