// The per-cell bake report as a text table and as JSON.
#include "hatch/bake/report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace hb = hatch::bake;

namespace {

/// 3 tones × 2 levels (sizes 16, 32) with a filled report; cell (2, 1) is out of tolerance.
hb::Tam syntheticTam() {
    hb::TamSpec spec;
    spec.toneCount = 3;
    spec.finestSize = 32;
    spec.levelCount = 2;
    spec.seed = 4242;
    spec.strokeImage = "pens/\"nib\"\\1.png";
    hb::Tam tam = hb::makeEmptyTam(spec);
    for (uint32_t tone = 0; tone < 3; ++tone)
        for (uint32_t level = 0; level < 2; ++level) {
            hb::CellReport& c = tam.report[tone * 2 + level];
            c.tone = tone;
            c.level = level;
            c.size = 16u << level;
            c.target = 0.2 * (tone + 1);
            c.measured = c.target + 0.001 * (level + 1);
            c.darkness = c.measured;
            c.strokes = 10 * (tone + 1) + level;
            c.added = 3 + tone + level;
            c.steps = 2 * c.added;
            c.withinTolerance = true;
        }
    tam.report[2 * 2 + 1].measured = tam.report[2 * 2 + 1].target + 0.05;
    tam.report[2 * 2 + 1].withinTolerance = false;
    tam.device = "CPU \"reference\"\tbaker";
    tam.bakeSeconds = 1.25;
    return tam;
}

/// A minimal JSON validator (RFC 8259 grammar), enough to prove the output parses.
class JsonChecker {
public:
    explicit JsonChecker(const std::string& text) : s_(text) {}
    bool valid() {
        skipSpace();
        if (!value())
            return false;
        skipSpace();
        return i_ == s_.size();
    }
    int objects = 0;

private:
    bool value() {
        if (i_ >= s_.size())
            return false;
        switch (s_[i_]) {
        case '{':
            return object();
        case '[':
            return array();
        case '"':
            return string();
        case 't':
            return literal("true");
        case 'f':
            return literal("false");
        case 'n':
            return literal("null");
        default:
            return number();
        }
    }
    bool object() {
        ++objects;
        ++i_;
        skipSpace();
        if (peek('}'))
            return ++i_, true;
        for (;;) {
            skipSpace();
            if (!peek('"') || !string())
                return false;
            skipSpace();
            if (!peek(':'))
                return false;
            ++i_;
            skipSpace();
            if (!value())
                return false;
            skipSpace();
            if (peek('}'))
                return ++i_, true;
            if (!peek(','))
                return false;
            ++i_;
        }
    }
    bool array() {
        ++i_;
        skipSpace();
        if (peek(']'))
            return ++i_, true;
        for (;;) {
            skipSpace();
            if (!value())
                return false;
            skipSpace();
            if (peek(']'))
                return ++i_, true;
            if (!peek(','))
                return false;
            ++i_;
        }
    }
    bool string() {
        ++i_;
        while (i_ < s_.size()) {
            const auto c = static_cast<unsigned char>(s_[i_++]);
            if (c == '"')
                return true;
            if (c < 0x20)
                return false;
            if (c == '\\') {
                if (i_ >= s_.size())
                    return false;
                const char e = s_[i_++];
                if (e == 'u') {
                    for (int k = 0; k < 4; ++k)
                        if (i_ >= s_.size() || !std::isxdigit(static_cast<unsigned char>(s_[i_++])))
                            return false;
                } else if (std::string("\"\\/bfnrt").find(e) == std::string::npos) {
                    return false;
                }
            }
        }
        return false;
    }
    bool number() {
        const size_t start = i_;
        if (peek('-'))
            ++i_;
        if (!digits())
            return false;
        if (s_[start + (s_[start] == '-')] == '0' && i_ - start > 1u + (s_[start] == '-'))
            return false; // leading zero
        if (peek('.')) {
            ++i_;
            if (!digits())
                return false;
        }
        if (peek('e') || peek('E')) {
            ++i_;
            if (peek('+') || peek('-'))
                ++i_;
            if (!digits())
                return false;
        }
        return true;
    }
    bool digits() {
        const size_t start = i_;
        while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_])))
            ++i_;
        return i_ > start;
    }
    bool literal(const std::string& word) {
        if (s_.compare(i_, word.size(), word) != 0)
            return false;
        i_ += word.size();
        return true;
    }
    bool peek(char c) const { return i_ < s_.size() && s_[i_] == c; }
    void skipSpace() {
        while (i_ < s_.size() && std::string(" \t\r\n").find(s_[i_]) != std::string::npos)
            ++i_;
    }
    const std::string& s_;
    size_t i_ = 0;
};

size_t countOf(const std::string& text, const std::string& needle) {
    size_t n = 0;
    for (size_t p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1))
        ++n;
    return n;
}

std::vector<std::string> linesOf(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    return lines;
}

} // namespace

TEST(ReportJson, IsValidJsonWithEveryCell) {
    const hb::Tam tam = syntheticTam();
    const std::string json = hb::reportJson(tam);
    JsonChecker checker(json);
    ASSERT_TRUE(checker.valid()) << json;
    EXPECT_EQ(checker.objects, 1 + 1 + 6) << "top level, spec, six cells";
    EXPECT_EQ(countOf(json, "{\"tone\": "), 6u);
    for (uint32_t tone = 0; tone < 3; ++tone)
        for (uint32_t level = 0; level < 2; ++level) {
            const std::string key = "{\"tone\": " + std::to_string(tone) +
                                    ", \"level\": " + std::to_string(level) +
                                    ", \"size\": " + std::to_string(16u << level) + ",";
            EXPECT_EQ(countOf(json, key), 1u) << key;
        }
    EXPECT_EQ(countOf(json, "\"withinTolerance\": false"), 1u);
    EXPECT_EQ(countOf(json, "\"withinTolerance\": true"), 5u);
}

TEST(ReportJson, HasTheSpecDeviceAndTime) {
    const hb::Tam tam = syntheticTam();
    const std::string json = hb::reportJson(tam);
    for (const std::string key :
         {"\"finestSize\": 32", "\"levelCount\": 2", "\"toneCount\": 3", "\"seed\": 4242",
          "\"bakeSeconds\": 1.25", "\"gamma\": 2.2", "\"candidates\": 1000", "\"cells\": ["})
        EXPECT_NE(json.find(key), std::string::npos) << key;
    EXPECT_NE(json.find(std::string("\"style\": \"") + hb::toString(tam.spec.style) + "\""),
              std::string::npos);
    EXPECT_NE(json.find(std::string("\"toneCurve\": \"") + hb::toString(tam.spec.toneCurve) + "\""),
              std::string::npos);
    EXPECT_NE(
        json.find(std::string("\"toneMeasure\": \"") + hb::toString(tam.spec.toneMeasure) + "\""),
        std::string::npos);
    EXPECT_NE(json.find("\"device\": \"CPU \\\"reference\\\"\\tbaker\""), std::string::npos);
    EXPECT_NE(json.find("\"strokeImage\": \"pens/\\\"nib\\\"\\\\1.png\""), std::string::npos);
}

TEST(ReportJson, NonFiniteNumbersBecomeNull) {
    hb::Tam tam = syntheticTam();
    tam.report[0].measured = std::numeric_limits<double>::quiet_NaN();
    tam.bakeSeconds = std::numeric_limits<double>::infinity();
    const std::string json = hb::reportJson(tam);
    EXPECT_TRUE(JsonChecker(json).valid()) << json;
    EXPECT_NE(json.find("\"measured\": null"), std::string::npos);
    EXPECT_NE(json.find("\"bakeSeconds\": null"), std::string::npos);
}

TEST(ReportJson, EmptyReportIsStillValid) {
    hb::Tam tam = syntheticTam();
    tam.report.clear();
    const std::string json = hb::reportJson(tam);
    EXPECT_TRUE(JsonChecker(json).valid()) << json;
    EXPECT_NE(json.find("\"cells\": []"), std::string::npos);
}

TEST(ReportJson, StringsAreEscaped) {
    EXPECT_EQ(hb::jsonString("plain"), "\"plain\"");
    EXPECT_EQ(hb::jsonString("a\"b\\c"), "\"a\\\"b\\\\c\"");
    EXPECT_EQ(hb::jsonString("\n\t\r"), "\"\\n\\t\\r\"");
    EXPECT_EQ(hb::jsonString(std::string("\x01\x1f", 2)), "\"\\u0001\\u001f\"");
    EXPECT_EQ(hb::jsonString("caf\xc3\xa9"), "\"caf\xc3\xa9\"");       // valid UTF-8 kept
    EXPECT_EQ(hb::jsonString("bad\xff\xc3"), "\"bad\\ufffd\\ufffd\""); // invalid bytes replaced
    EXPECT_EQ(hb::jsonString("\xed\xa0\x80"), "\"\\ufffd\\ufffd\\ufffd\""); // surrogate
}

TEST(ReportTable, OneRowPerCellAndASummary) {
    const hb::Tam tam = syntheticTam();
    const std::string table = hb::reportTable(tam);
    const auto lines = linesOf(table);
    ASSERT_EQ(lines.size(), 2u + 6u + 1u) << table;
    EXPECT_EQ(table.back(), '\n');
    for (size_t i = 0; i < 6; ++i) {
        std::istringstream row(lines[2 + i]);
        uint32_t tone = 99, level = 99, size = 0;
        row >> tone >> level >> size;
        EXPECT_EQ(tone, tam.report[i].tone) << lines[2 + i];
        EXPECT_EQ(level, tam.report[i].level) << lines[2 + i];
        EXPECT_EQ(size, tam.report[i].size) << lines[2 + i];
        EXPECT_EQ(lines[2 + i].size(), lines[0].size()) << "fixed width";
        EXPECT_EQ(lines[2 + i].size(), lines[1].size()) << "fixed width";
    }
    EXPECT_NE(lines[2 + 5].find("NO"), std::string::npos);
    EXPECT_NE(lines[2 + 0].find("yes"), std::string::npos);
    EXPECT_NE(lines[2 + 5].find("0.0500"), std::string::npos) << lines[2 + 5];

    const std::string& summary = lines.back();
    EXPECT_NE(summary.find("- (>= 64 px)"), std::string::npos) << summary;
    EXPECT_NE(summary.find("0.0500 (< 64 px)"), std::string::npos) << summary;
    EXPECT_NE(summary.find("strokes 27"), std::string::npos) << summary; // sum of `added`
    EXPECT_NE(summary.find("1.250 s"), std::string::npos) << summary;
    EXPECT_NE(summary.find("device CPU \"reference\" baker"), std::string::npos) << summary;
}
