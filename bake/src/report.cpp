#include "hatch/bake/report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

namespace hatch::bake {
namespace {

/// printf into a std::string (lines of the table are short).
template <class... Args> std::string printfString(const char* fmt, Args... args) {
    char buffer[256];
    const int n = std::snprintf(buffer, sizeof buffer, fmt, args...);
    return n < 0 ? std::string() : std::string(buffer, std::min(size_t(n), sizeof buffer - 1));
}

/// Length of the valid UTF-8 sequence at text[i], or 0 if it is not valid.
size_t utf8SequenceLength(std::string_view text, size_t i) {
    const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    size_t length = 0;
    uint32_t code = 0;
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
        code = lead & 0x1Fu;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        code = lead & 0x0Fu;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        code = lead & 0x07u;
    } else {
        return 0;
    }
    if (i + length > text.size())
        return 0;
    for (size_t k = 1; k < length; ++k) {
        if ((byte(i + k) & 0xC0u) != 0x80u)
            return 0;
        code = (code << 6) | (byte(i + k) & 0x3Fu);
    }
    const bool overlong = (length == 3 && code < 0x800) || (length == 4 && code < 0x10000);
    const bool surrogate = code >= 0xD800 && code <= 0xDFFF;
    return overlong || surrogate || code > 0x10FFFF ? 0 : length;
}

std::string jsonNumber(double v) {
    if (!std::isfinite(v))
        return "null";
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    return ec == std::errc() ? std::string(buffer, end) : "null";
}

template <class T> std::string jsonArray(const std::vector<T>& values) {
    std::string out = "[";
    for (size_t i = 0; i < values.size(); ++i) {
        if (i > 0)
            out += ", ";
        if constexpr (std::is_floating_point_v<T>)
            out += jsonNumber(values[i]);
        else
            out += std::to_string(values[i]);
    }
    return out + "]";
}

/// Builds `"key": value` members, comma-separated, at one indentation.
class JsonMembers {
public:
    explicit JsonMembers(std::string indent) : indent_(std::move(indent)) {}
    JsonMembers& raw(std::string_view key, const std::string& value) {
        text_ += (text_.empty() ? "" : ",\n") + indent_ + jsonString(key) + ": " + value;
        return *this;
    }
    JsonMembers& str(std::string_view key, std::string_view value) {
        return raw(key, jsonString(value));
    }
    JsonMembers& num(std::string_view key, double value) { return raw(key, jsonNumber(value)); }
    JsonMembers& num(std::string_view key, uint64_t value) {
        return raw(key, std::to_string(value));
    }
    JsonMembers& num(std::string_view key, uint32_t value) {
        return raw(key, std::to_string(value));
    }
    JsonMembers& boolean(std::string_view key, bool value) {
        return raw(key, value ? "true" : "false");
    }
    const std::string& text() const { return text_; }

private:
    std::string indent_;
    std::string text_;
};

std::string specJson(const TamSpec& s) {
    JsonMembers m("    ");
    m.num("toneCount", s.toneCount)
        .str("toneCurve", toString(s.toneCurve))
        .num("gamma", s.gamma)
        .raw("toneTargets", jsonArray(s.toneTargets))
        .num("finestSize", s.finestSize)
        .num("levelCount", s.levelCount)
        .num("strokeWidth", s.strokeWidth)
        .num("lengthMin", s.lengthMin)
        .num("lengthMax", s.lengthMax)
        .num("jitterDegrees", s.jitterDegrees)
        .str("strokeImage", s.strokeImage)
        .str("style", toString(s.style))
        .num("baseAngle", s.baseAngle)
        .raw("layerAngles", jsonArray(s.layerAngles))
        .raw("columnLayers", jsonArray(s.columnLayers))
        .num("candidates", s.candidates)
        .num("candidatesDark", s.candidatesDark)
        .num("toneTolerance", s.toneTolerance)
        .num("coarseToneTolerance", s.coarseToneTolerance)
        .str("toneMeasure", toString(s.toneMeasure))
        .num("seed", s.seed);
    return "{\n" + m.text() + "\n  }";
}

std::string cellJson(const CellReport& c) {
    JsonMembers m("");
    m.num("tone", c.tone)
        .num("level", c.level)
        .num("size", c.size)
        .num("target", c.target)
        .num("measured", c.measured)
        .num("darkness", c.darkness)
        .num("strokes", c.strokes)
        .num("added", c.added)
        .num("steps", c.steps)
        .boolean("withinTolerance", c.withinTolerance);
    std::string flat = m.text();
    std::replace(flat.begin(), flat.end(), '\n', ' ');
    return "{" + flat + "}";
}

/// `text` with control characters replaced by spaces, so it stays on its line.
std::string printable(std::string text) {
    for (char& c : text)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F)
            c = ' ';
    return text;
}

/// "0.0123" or "-" when no cell of that size class exists.
std::string maxErrorText(const Tam& tam, bool large) {
    double maxError = -1;
    for (const CellReport& c : tam.report)
        if ((c.size >= 64) == large)
            maxError = std::max(maxError, std::abs(c.measured - c.target));
    return maxError < 0 ? std::string("-") : printfString("%.4f", maxError);
}

} // namespace

std::string jsonString(std::string_view text) {
    std::string out = "\"";
    for (size_t i = 0; i < text.size();) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += char(c);
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\t') {
            out += "\\t";
        } else if (c == '\r') {
            out += "\\r";
        } else if (c < 0x20 || c == 0x7F) {
            out += printfString("\\u%04x", unsigned(c));
        } else if (c < 0x80) {
            out += char(c);
        } else if (const size_t n = utf8SequenceLength(text, i); n > 0) {
            out.append(text.substr(i, n));
            i += n;
            continue;
        } else {
            out += "\\ufffd";
        }
        ++i;
    }
    return out + "\"";
}

std::string reportTable(const Tam& tam) {
    std::string out = "tone level  size  target measured |error| strokes   added  ok\n";
    out += "---- ----- ----- ------- -------- ------- ------- ------- ---\n";
    uint64_t totalAdded = 0;
    for (const CellReport& c : tam.report) {
        out += printfString("%4u %5u %5u %7.4f %8.4f %7.4f %7u %7u %3s\n", c.tone, c.level, c.size,
                            c.target, c.measured, std::abs(c.measured - c.target), c.strokes,
                            c.added, c.withinTolerance ? "yes" : "NO");
        totalAdded += c.added;
    }
    out += "max |error| " + maxErrorText(tam, true) + " (>= 64 px), " + maxErrorText(tam, false) +
           " (< 64 px); strokes " + std::to_string(totalAdded) + "; bake " +
           printfString("%.3f", tam.bakeSeconds) + " s; device " +
           printable(tam.device.empty() ? std::string("unknown") : tam.device) + "\n";
    return out;
}

std::string reportJson(const Tam& tam) {
    std::string cells = "[";
    for (size_t i = 0; i < tam.report.size(); ++i)
        cells += (i == 0 ? "\n    " : ",\n    ") + cellJson(tam.report[i]);
    cells += tam.report.empty() ? "]" : "\n  ]";

    JsonMembers top("  ");
    top.raw("spec", specJson(tam.spec))
        .str("device", tam.device)
        .num("bakeSeconds", tam.bakeSeconds)
        .num("mipCount", tam.mipCount)
        .num("strokeCount", uint64_t(tam.strokes.size()))
        .raw("cells", cells);
    return "{\n" + top.text() + "\n}\n";
}

} // namespace hatch::bake
