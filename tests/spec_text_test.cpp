// TamSpec as text: exact keys, round trips for every enum value, strict rejection of bad values.
#include "hatch/bake/spec_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace hatch::bake;
using hatch::Result;

namespace {

const std::vector<std::string> kExpectedKeys = {"tone-count",
                                                "tone-curve",
                                                "gamma",
                                                "tone-targets",
                                                "finest-size",
                                                "level-count",
                                                "stroke-width",
                                                "length-min",
                                                "length-max",
                                                "jitter",
                                                "stroke-image",
                                                "style",
                                                "base-angle",
                                                "layer-angles",
                                                "column-layers",
                                                "candidates",
                                                "candidates-dark",
                                                "tone-tolerance",
                                                "coarse-tone-tolerance",
                                                "tone-measure",
                                                "seed"};

TamSpec roundTrip(const TamSpec& spec) {
    auto parsed = specFromText(specToText(spec));
    EXPECT_TRUE(parsed.ok()) << parsed.error().message << "\n" << specToText(spec);
    return parsed.ok() ? *parsed : TamSpec{};
}

/// A spec with every field away from its default.
TamSpec unusualSpec() {
    TamSpec s;
    s.toneCount = 3;
    s.toneCurve = ToneCurve::Explicit;
    s.gamma = 1.0 / 3.0;
    s.toneTargets = {0.1, 0.2000000000000001, 1e-300};
    s.finestSize = 512;
    s.levelCount = 6;
    s.strokeWidth = 0.1 + 0.2;
    s.lengthMin = 5e-324; // smallest subnormal
    s.lengthMax = 0.9999999999999999;
    s.jitterDegrees = -0.0;
    s.strokeImage = "/some dir/stroke image.png";
    s.style = HatchStyle::Custom;
    s.baseAngle = -12.5;
    s.layerAngles = {0, 33.3, 1e300};
    s.columnLayers = {1, 2, 4294967295u};
    s.candidates = 7;
    s.candidatesDark = 4294967295u;
    s.toneTolerance = 0.003;
    s.coarseToneTolerance = 123456789.125;
    s.toneMeasure = ToneMeasure::NonWhiteFraction;
    s.seed = std::numeric_limits<uint64_t>::max();
    return s;
}

} // namespace

TEST(SpecText, KeysAreExactlyTheDocumentedOnesInStableOrder) {
    std::vector<std::string> keys;
    for (const SpecField& field : specFields()) {
        keys.push_back(field.key);
        EXPECT_FALSE(field.valueHint.empty()) << field.key;
        EXPECT_NE(field.help.find("default"), std::string::npos) << field.key;
    }
    EXPECT_EQ(keys, kExpectedKeys);
}

TEST(SpecText, TextHasOneLinePerFieldInFieldOrder) {
    const std::string text = specToText(TamSpec{});
    std::string expected;
    for (const SpecField& field : specFields())
        expected += field.key + "=" + getSpecField(TamSpec{}, field.key) + "\n";
    EXPECT_EQ(text, expected);
    EXPECT_NE(text.find("tone-count=16\n"), std::string::npos);
    EXPECT_NE(text.find("gamma=2.2\n"), std::string::npos);
    EXPECT_NE(text.find("style=cross90\n"), std::string::npos);
    EXPECT_NE(text.find("tone-targets=\n"), std::string::npos);
}

TEST(SpecText, DefaultSpecRoundTrips) {
    EXPECT_EQ(roundTrip(TamSpec{}), TamSpec{});
}

TEST(SpecText, UnusualValuesRoundTripBitExactly) {
    const TamSpec spec = unusualSpec();
    const TamSpec back = roundTrip(spec);
    EXPECT_EQ(back, spec);
    EXPECT_EQ(std::signbit(back.jitterDegrees), std::signbit(spec.jitterDegrees));
    EXPECT_EQ(getSpecField(spec, "gamma"), "0.3333333333333333");
    EXPECT_EQ(getSpecField(spec, "stroke-width"), "0.30000000000000004");
}

TEST(SpecText, EveryEnumValueRoundTrips) {
    for (ToneCurve v : {ToneCurve::Linear, ToneCurve::Gamma, ToneCurve::Explicit}) {
        TamSpec s;
        s.toneCurve = v;
        EXPECT_EQ(roundTrip(s), s) << toString(v);
        EXPECT_EQ(getSpecField(s, "tone-curve"), toString(v));
    }
    for (HatchStyle v : {HatchStyle::Parallel, HatchStyle::Cross90, HatchStyle::Cross45,
                         HatchStyle::Cross25, HatchStyle::Custom, HatchStyle::Stipple}) {
        TamSpec s;
        s.style = v;
        EXPECT_EQ(roundTrip(s), s) << toString(v);
        EXPECT_EQ(getSpecField(s, "style"), toString(v));
    }
    for (ToneMeasure v : {ToneMeasure::Darkness, ToneMeasure::NonWhiteFraction}) {
        TamSpec s;
        s.toneMeasure = v;
        EXPECT_EQ(roundTrip(s), s) << toString(v);
        EXPECT_EQ(getSpecField(s, "tone-measure"), toString(v));
    }
}

TEST(SpecText, SetAndGetAgreeForEveryField) {
    const TamSpec source = unusualSpec();
    TamSpec target;
    for (const SpecField& field : specFields()) {
        const std::string value = getSpecField(source, field.key);
        ASSERT_TRUE(setSpecField(target, field.key, value).ok()) << field.key << "=" << value;
        EXPECT_EQ(getSpecField(target, field.key), value) << field.key;
    }
    EXPECT_EQ(target, source);
}

TEST(SpecText, AcceptsListsWithSpacesAndEmptyLists) {
    TamSpec s;
    ASSERT_TRUE(setSpecField(s, "tone-targets", "0.25, 0.5 ,0.75").ok());
    EXPECT_EQ(s.toneTargets, (std::vector<double>{0.25, 0.5, 0.75}));
    ASSERT_TRUE(setSpecField(s, "tone-targets", "").ok());
    EXPECT_TRUE(s.toneTargets.empty());
    ASSERT_TRUE(setSpecField(s, "column-layers", "1,3,2").ok());
    EXPECT_EQ(s.columnLayers, (std::vector<uint32_t>{1, 3, 2}));
    ASSERT_TRUE(setSpecField(s, "stroke-image", "").ok());
    EXPECT_TRUE(s.strokeImage.empty());
}

struct BadValue {
    const char* key;
    const char* value;
    const char* reason; ///< expected in the message
};

TEST(SpecText, RejectsBadValuesNamingTheKeyAndLeavesTheSpecUnchanged) {
    const BadValue cases[] = {
        {"tone-count", "abc", "is not an unsigned integer"},
        {"tone-count", "-1", "is not an unsigned integer"},
        {"tone-count", "+1", "is not an unsigned integer"},
        {"tone-count", "1.5", "is not an unsigned integer"},
        {"tone-count", "16x", "is not an unsigned integer"},
        {"tone-count", " 16", "is not an unsigned integer"},
        {"tone-count", "", "is not an unsigned integer"},
        {"tone-count", "4294967296", "out of range"},
        {"finest-size", "0x100", "is not an unsigned integer"},
        {"level-count", "five", "is not an unsigned integer"},
        {"candidates", "-0", "is not an unsigned integer"},
        {"candidates-dark", "1e3", "is not an unsigned integer"},
        {"seed", "18446744073709551616", "out of range"},
        {"seed", "-5", "is not an unsigned integer"},
        {"gamma", "abc", "is not a number"},
        {"gamma", "2.2.2", "is not a number"},
        {"gamma", "2.2 ", "is not a number"},
        {"gamma", "", "is not a number"},
        {"gamma", "nan", "is not a finite number"},
        {"stroke-width", "inf", "is not a finite number"},
        {"length-min", "-infinity", "is not a finite number"},
        {"length-max", "1e999", "out of the range"},
        {"jitter", "0x1p3", "is not a number"},
        {"base-angle", "1,5", "is not a number"},
        {"tone-tolerance", "1%", "is not a number"},
        {"coarse-tone-tolerance", ".", "is not a number"},
        {"tone-targets", "0.1,,0.3", "item 2"},
        {"tone-targets", "0.1,nan", "is not a finite number"},
        {"tone-targets", "0.1,", "item 2"},
        {"layer-angles", "0;90", "is not a number"},
        {"column-layers", "1,-2", "is not an unsigned integer"},
        {"column-layers", "1,99999999999", "out of range"},
        {"tone-curve", "Linear", "is not one of linear|gamma|explicit"},
        {"tone-curve", "", "is not one of"},
        {"style", "cross60", "is not one of parallel|cross90|cross45|cross25|custom|stipple"},
        {"tone-measure", "lightness", "is not one of darkness|nonwhite"},
        {"stroke-image", "a\nb", "line break"},
    };
    for (const BadValue& c : cases) {
        TamSpec spec = unusualSpec();
        const Result<void> result = setSpecField(spec, c.key, c.value);
        ASSERT_FALSE(result.ok()) << c.key << "=" << c.value;
        const std::string& message = result.error().message;
        EXPECT_EQ(message.rfind(std::string(c.key) + ": ", 0), 0u) << message;
        EXPECT_NE(message.find(c.reason), std::string::npos) << message;
        EXPECT_EQ(spec, unusualSpec()) << c.key << "=" << c.value;
    }
}

TEST(SpecText, ErrorMessageHasTheDocumentedForm) {
    TamSpec spec;
    const Result<void> result = setSpecField(spec, "tone-count", "abc");
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.error().message, "tone-count: 'abc' is not an unsigned integer");
}

TEST(SpecText, RejectsUnknownKeys) {
    TamSpec spec;
    const Result<void> result = setSpecField(spec, "tone_count", "4");
    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().message.find("tone_count"), std::string::npos);
    EXPECT_EQ(getSpecField(spec, "tone_count"), "");
}

TEST(SpecText, FromTextAllowsCommentsBlankLinesCrLfAndSpaces) {
    auto spec = specFromText("# a comment\n\n  tone-count = 4\r\nstyle=stipple\n   # indented\n"
                             "seed=42");
    ASSERT_TRUE(spec.ok()) << spec.error().message;
    TamSpec expected;
    expected.toneCount = 4;
    expected.style = HatchStyle::Stipple;
    expected.seed = 42;
    EXPECT_EQ(*spec, expected);
}

TEST(SpecText, FromTextErrorsNameTheLine) {
    auto unknown = specFromText("tone-count=4\nfoo=1\n");
    ASSERT_FALSE(unknown.ok());
    EXPECT_NE(unknown.error().message.find("line 2"), std::string::npos);
    EXPECT_NE(unknown.error().message.find("foo"), std::string::npos);

    auto bad = specFromText("\n\ngamma=x\n");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().message, "line 3: gamma: 'x' is not a number");

    auto noEquals = specFromText("tone-count 4\n");
    ASSERT_FALSE(noEquals.ok());
    EXPECT_NE(noEquals.error().message.find("key=value"), std::string::npos);

    auto duplicate = specFromText("seed=1\nseed=2\n");
    ASSERT_FALSE(duplicate.ok());
    EXPECT_NE(duplicate.error().message.find("duplicate"), std::string::npos);
}

TEST(SpecText, FromTextOfNothingIsTheDefault) {
    auto spec = specFromText("");
    ASSERT_TRUE(spec.ok());
    EXPECT_EQ(*spec, TamSpec{});
}
