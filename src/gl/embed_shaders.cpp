// Build-time generator: embeds shader files into a C++ source as strings, expanding `#include "name"` lines
// from the include folders and adding #line directives so driver messages point at the right file and line.
// Usage: embed_shaders OUTPUT.cpp -I DIR [-I DIR ...] SHADER [SHADER ...]
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

fs::path findInclude(const std::vector<fs::path>& dirs, const std::string& name)
{
    for (const fs::path& dir : dirs)
        if (fs::exists(dir / name)) return dir / name;
    return {};
}

// The shader with its includes expanded; included file k is GLSL source string k in driver messages.
std::string expand(const fs::path& path, const std::vector<fs::path>& dirs)
{
    std::istringstream lines(readText(path));
    std::ostringstream out;
    std::string line;
    int line_number = 0;
    int next_source = 1;
    const std::string directive = "#include \"";
    while (std::getline(lines, line)) {
        ++line_number;
        if (line.rfind(directive, 0) != 0) {
            out << line << '\n';
            continue;
        }
        const size_t end = line.find('"', directive.size());
        const std::string name = line.substr(directive.size(), end - directive.size());
        const fs::path found = end == std::string::npos ? fs::path() : findInclude(dirs, name);
        if (found.empty())
            throw std::runtime_error(path.string() + ":" + std::to_string(line_number) + ": cannot find " + name);
        const int source = next_source++;
        out << "// begin " << name << " (source string " << source << " in driver messages)\n#line 1 " << source
            << '\n'
            << readText(found);
        out << "\n#line " << line_number + 1 << " 0\n";
    }
    return out.str();
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc < 3) {
        std::fprintf(stderr, "usage: embed_shaders OUTPUT.cpp -I DIR [-I DIR ...] SHADER [SHADER ...]\n");
        return 2;
    }
    std::vector<fs::path> dirs;
    std::vector<fs::path> shaders;
    for (int i = 2; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "-I" && i + 1 < argc) dirs.emplace_back(argv[++i]);
        else shaders.emplace_back(arg);
    }
    try {
        std::ostringstream body;
        std::ostringstream table;
        int index = 0;
        for (const fs::path& shader : shaders) {
            const std::string source = expand(shader, dirs);
            if (source.find(")fpglsl\"") != std::string::npos)
                throw std::runtime_error(shader.string() + " contains the raw-string delimiter");
            body << "const char kShader" << index << "[] = R\"fpglsl(" << source << ")fpglsl\";\n\n";
            table << "    {\"" << shader.filename().string() << "\", kShader" << index << "},\n";
            ++index;
        }
        std::ostringstream out;
        out << "// Generated at build time by src/gl/embed_shaders.cpp from shaders/; do not edit.\n"
            << "#include \"gl/shader_sources.h\"\n\n#include <cassert>\n\nnamespace fp {\nnamespace {\n\n"
            << body.str() << "struct Embedded {\n    std::string_view name;\n    std::string_view source;\n};\n\n"
            << "constexpr Embedded kEmbedded[] = {\n"
            << table.str() << "};\n\n}  // namespace\n\n"
            << "std::string_view embeddedShader(std::string_view name)\n{\n"
            << "    for (const Embedded& shader : kEmbedded)\n        if (shader.name == name) return shader.source;\n"
            << "    assert(false && \"no embedded shader of that name\");\n    return {};\n}\n\n}  // namespace fp\n";
        const std::string content = out.str();
        // Rewrite only on change so dependants do not rebuild needlessly.
        if (fs::exists(argv[1]) && readText(argv[1]) == content) return 0;
        std::ofstream file(argv[1], std::ios::binary | std::ios::trunc);
        file << content;
        if (!file) throw std::runtime_error(std::string("cannot write ") + argv[1]);
    } catch (const std::exception& error) {
        std::fprintf(stderr, "embed_shaders: %s\n", error.what());
        return 1;
    }
    return 0;
}
