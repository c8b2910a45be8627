// escapedText: user bytes in one-line messages.
#include "hatch/samples/failure.hpp"
#include "hatch/samples/message_text.hpp"

#include <gtest/gtest.h>

using hatch::samples::escapedText;

TEST(MessageText, PrintableTextAndUtf8StayAsTheyAre) {
    EXPECT_EQ(escapedText("plain /path/to file.png"), "plain /path/to file.png");
    EXPECT_EQ(escapedText("45\xc2\xb0 caf\xc3\xa9 \xe2\x9c\x93"),
              "45\xc2\xb0 caf\xc3\xa9 \xe2\x9c\x93");
}

TEST(MessageText, ControlsEscapesNulAndInvalidUtf8AreEscaped) {
    EXPECT_EQ(escapedText(std::string_view("a\0b", 3)), "a\\x00b");
    EXPECT_EQ(escapedText("\x1b[2J\x07\x7f"), "\\x1b[2J\\x07\\x7f");
    EXPECT_EQ(escapedText("line\nnext\r\t"), "line\\nnext\\r\\t");
    EXPECT_EQ(escapedText("\xff\xfe"), "\\xff\\xfe");
    EXPECT_EQ(escapedText("\xc2\x9b"), "\\xc2\\x9b");          // C1 CSI
    EXPECT_EQ(escapedText("\xc0\xaf"), "\\xc0\\xaf");          // overlong '/'
    EXPECT_EQ(escapedText("\xed\xa0\x80"), "\\xed\\xa0\\x80"); // a surrogate
    EXPECT_EQ(escapedText("\xe2\x80\xae"), "\\xe2\\x80\\xae"); // right-to-left override
    EXPECT_EQ(escapedText("\xe2\x9c"), "\\xe2\\x9c");          // cut sequence
}

TEST(MessageText, LongTextIsCutAtACharacterWithItsSize) {
    EXPECT_EQ(escapedText(std::string(10, 'x'), 4), "xxxx...(10 bytes)");
    EXPECT_EQ(escapedText("ab\xc3\xa9", 3), "ab...(4 bytes)");
    // The limit is on the escaped text: four bytes a control byte.
    EXPECT_EQ(escapedText(std::string(5, '\x01'), 8), "\\x01\\x01...(5 bytes)");
    EXPECT_LT(escapedText(std::string(100000, '\xff')).size(),
              hatch::samples::kMaxMessageBytes + 32);
    const std::string huge(8u << 20, 'z');
    EXPECT_LT(escapedText(huge).size(), hatch::samples::kMaxMessageBytes + 32);
}

TEST(MessageText, QuotedCutsAndEscapes) {
    EXPECT_EQ(hatch::samples::quoted(std::string_view("a\x01")), "'a\\x01'");
    EXPECT_LT(hatch::samples::quoted(std::string(5000, 'q')).size(), 260u);
}
