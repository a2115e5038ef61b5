#include "FoamPolyMeshReader.hpp"

#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace pneuBendTest {

namespace {

/// The file's tokens: ( ) { } ; are single tokens, everything else is split at white
/// space; comments are dropped and the FoamFile header dictionary is skipped.
class Tokens {
public:
    explicit Tokens(const std::string& fileName) : fileName_(fileName)
    {
        std::ifstream in(fileName);
        if (!in) fail("cannot open");
        std::stringstream buffer;
        buffer << in.rdbuf();
        tokenise(buffer.str());
        if (pos_ < tokens_.size() && tokens_[pos_] == "FoamFile") {
            ++pos_;
            expect("{");
            for (int depth = 1; depth > 0;) {
                const std::string& t = next();
                if (t == "{") ++depth;
                if (t == "}") --depth;
                if (t == "format" && depth == 1 && peek() != "ascii") fail("not ascii (format " + peek() + ")");
                if (t == "class" && depth == 1 && peek() == "faceCompactList") fail("compact face list not supported");
            }
        }
    }

    bool atEnd() const { return pos_ >= tokens_.size(); }
    const std::string& peek() const
    {
        static const std::string end;
        return atEnd() ? end : tokens_[pos_];
    }
    const std::string& next()
    {
        if (atEnd()) fail("unexpected end of file");
        return tokens_[pos_++];
    }
    void expect(const std::string& token)
    {
        const std::string& t = next();
        if (t != token) fail("expected '" + token + "', found '" + t + "'");
    }
    long nextInteger()
    {
        const std::string& t = next();
        std::size_t used = 0;
        long value = 0;
        try {
            value = std::stol(t, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != t.size() || t.empty()) fail("expected an integer, found '" + t + "'");
        return value;
    }
    double nextReal()
    {
        const std::string& t = next();
        std::size_t used = 0;
        double value = 0.0;
        try {
            value = std::stod(t, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != t.size() || t.empty()) fail("expected a number, found '" + t + "'");
        return value;
    }
    [[noreturn]] void fail(const std::string& reason) const
    {
        throw std::runtime_error(fileName_ + ": " + reason);
    }

private:
    void tokenise(const std::string& s)
    {
        std::string word;
        auto flush = [&] {
            if (!word.empty()) tokens_.push_back(word);
            word.clear();
        };
        for (std::size_t i = 0; i < s.size(); ++i) {
            const char c = s[i];
            if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
                flush();
                while (i < s.size() && s[i] != '\n') ++i;
            } else if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
                flush();
                const std::size_t close = s.find("*/", i + 2);
                if (close == std::string::npos) fail("unterminated comment");
                i = close + 1;
            } else if (std::isspace(static_cast<unsigned char>(c))) {
                flush();
            } else if (c == '(' || c == ')' || c == '{' || c == '}' || c == ';') {
                flush();
                tokens_.emplace_back(1, c);
            } else {
                word += c;
            }
        }
        flush();
    }

    std::string fileName_;
    std::vector<std::string> tokens_;
    std::size_t pos_ = 0;
};

/// Reads the list size and the opening parenthesis.
long listStart(Tokens& tokens)
{
    const long n = tokens.nextInteger();
    if (n < 0) tokens.fail("negative list size");
    tokens.expect("(");
    return n;
}

} // namespace

std::vector<pneuBend::dem::Vec3> readFoamPoints(const std::string& fileName)
{
    Tokens tokens(fileName);
    const long n = listStart(tokens);
    std::vector<pneuBend::dem::Vec3> points;
    points.reserve(static_cast<std::size_t>(n));
    for (long i = 0; i < n; ++i) {
        tokens.expect("(");
        const double x = tokens.nextReal(), y = tokens.nextReal(), z = tokens.nextReal();
        tokens.expect(")");
        points.emplace_back(x, y, z);
    }
    tokens.expect(")");
    return points;
}

std::vector<std::vector<int>> readFoamFaces(const std::string& fileName)
{
    Tokens tokens(fileName);
    const long n = listStart(tokens);
    std::vector<std::vector<int>> faces(static_cast<std::size_t>(n));
    for (auto& face : faces) {
        const long size = listStart(tokens);
        if (size < 3) tokens.fail("face with fewer than 3 points");
        face.resize(static_cast<std::size_t>(size));
        for (int& label : face) {
            const long value = tokens.nextInteger();
            if (value < 0) tokens.fail("negative point label");
            label = static_cast<int>(value);
        }
        tokens.expect(")");
    }
    tokens.expect(")");
    return faces;
}

std::vector<FoamPatch> readFoamBoundary(const std::string& fileName)
{
    Tokens tokens(fileName);
    const long n = listStart(tokens);
    std::vector<FoamPatch> patches(static_cast<std::size_t>(n));
    for (FoamPatch& patch : patches) {
        patch.name = tokens.next();
        tokens.expect("{");
        bool haveStart = false, haveSize = false;
        while (tokens.peek() != "}") {
            const std::string key = tokens.next();
            if (key == "startFace") {
                patch.startFace = tokens.nextInteger();
                haveStart = true;
            } else if (key == "nFaces") {
                patch.nFaces = tokens.nextInteger();
                haveSize = true;
            } else if (key == "type") {
                patch.type = tokens.next();
            } else {  // any other entry, e.g. inGroups 1(wall); or a sub-dictionary
                int depth = 0;
                while (true) {
                    const std::string& t = tokens.next();
                    if (t == "(" || t == "{") ++depth;
                    if (t == ")" || t == "}") --depth;
                    if ((t == ";" && depth == 0) || (t == "}" && depth == 0)) break;
                }
                continue;
            }
            tokens.expect(";");
        }
        tokens.expect("}");
        if (!haveStart || !haveSize) tokens.fail("patch " + patch.name + " lacks startFace or nFaces");
    }
    tokens.expect(")");
    return patches;
}

FoamPatchSurface readFoamPatch(const std::string& polyMeshDir, const std::string& patchName)
{
    const std::vector<FoamPatch> patches = readFoamBoundary(polyMeshDir + "/boundary");
    const FoamPatch* patch = nullptr;
    for (const FoamPatch& p : patches) {
        if (p.name == patchName) patch = &p;
    }
    if (!patch) throw std::runtime_error(polyMeshDir + "/boundary: no patch " + patchName);
    const std::vector<std::vector<int>> faces = readFoamFaces(polyMeshDir + "/faces");
    if (patch->startFace < 0 || patch->nFaces < 0 ||
        static_cast<std::size_t>(patch->startFace + patch->nFaces) > faces.size()) {
        throw std::runtime_error(polyMeshDir + ": patch " + patchName + " exceeds the face list");
    }
    const std::vector<pneuBend::dem::Vec3> points = readFoamPoints(polyMeshDir + "/points");

    FoamPatchSurface surface;
    std::unordered_map<int, int> compact;
    for (long f = patch->startFace; f < patch->startFace + patch->nFaces; ++f) {
        std::vector<int> face;
        for (int label : faces[static_cast<std::size_t>(f)]) {
            if (static_cast<std::size_t>(label) >= points.size()) {
                throw std::runtime_error(polyMeshDir + "/faces: point label beyond the point list");
            }
            auto inserted = compact.emplace(label, static_cast<int>(surface.points.size()));
            if (inserted.second) surface.points.push_back(points[static_cast<std::size_t>(label)]);
            face.push_back(inserted.first->second);
        }
        surface.faces.push_back(std::move(face));
    }
    return surface;
}

} // namespace pneuBendTest
