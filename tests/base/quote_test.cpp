// Quoting echoed input: what is kept, what is escaped, where it is cut.
#include "base/quote.h"

#include <gtest/gtest.h>

#include <string>

namespace orchid {
namespace {

// Whether `s` holds a byte a terminal acts on: C0 controls and DEL.
bool has_control_byte(const std::string& s) {
  for (unsigned char b : s)
    if (b < 0x20 || b == 0x7F) return true;
  return false;
}

TEST(Quoted, KeepsPlainTextAsItIs) {
  EXPECT_EQ(quoted_input("dorsal-sepal"), "'dorsal-sepal'");
  EXPECT_EQ(quoted_input("inch", '"'), "\"inch\"");
  EXPECT_EQ(quoted_input(""), "''");
}

TEST(Quoted, KeepsValidNonAsciiText) {
  EXPECT_EQ(quoted_input("pétale"), "'pétale'");
  EXPECT_EQ(quoted_input("蘭 🌸"), "'蘭 🌸'");
}

TEST(Quoted, EscapesControlCharactersAndDel) {
  EXPECT_EQ(quoted_input("a\x1b[31mb"), "'a\\x1b[31mb'");
  EXPECT_EQ(quoted_input("\a\n\r\t\x7f"), "'\\x07\\x0a\\x0d\\x09\\x7f'");
  EXPECT_EQ(quoted_input(std::string("a\0b", 3)), "'a\\x00b'");
}

TEST(Quoted, EscapesTheQuoteAndTheBackslash) {
  EXPECT_EQ(quoted_input("it's"), "'it\\x27s'");
  EXPECT_EQ(quoted_input("say \"hi\"", '"'), "\"say \\x22hi\\x22\"");
  EXPECT_EQ(quoted_input("say \"hi\""), "'say \"hi\"'");
  EXPECT_EQ(quoted_input("a\\x1b"), "'a\\\\x1b'");  // an escape typed as text stays distinguishable
}

TEST(Quoted, EscapesEachByteThatIsNotUtf8) {
  EXPECT_EQ(quoted_input("a\xff"
                         "b"),
            "'a\\xffb'");
  EXPECT_EQ(quoted_input("\xc3"), "'\\xc3'");                             // a sequence cut short
  EXPECT_EQ(quoted_input("\xc0\xaf"), "'\\xc0\\xaf'");                    // an overlong '/'
  EXPECT_EQ(quoted_input("\xed\xa0\x80"), "'\\xed\\xa0\\x80'");           // a surrogate
  EXPECT_EQ(quoted_input("\xf4\x90\x80\x80"), "'\\xf4\\x90\\x80\\x80'");  // past U+10FFFF
}

TEST(Quoted, EscapesInvisibleCharactersThatActOnTheTerminal) {
  EXPECT_EQ(quoted_input("\xc2\x9b"
                         "31m"),
            "'\\u009b31m'");  // CSI as a C1 control
  EXPECT_EQ(quoted_input("ab\xe2\x80\xae"
                         "cd"),
            "'ab\\u202ecd'");  // right-to-left override
  EXPECT_EQ(quoted_input("\xe2\x80\xa8"), "'\\u2028'");
}

TEST(Quoted, CutsLongTextAndSaysItsLength) {
  const std::string id(1 << 20, 'a');
  EXPECT_EQ(quoted_input(id), "'" + std::string(64, 'a') + "'... (1048576 bytes)");
  EXPECT_EQ(quoted_input(std::string(64, 'a')), "'" + std::string(64, 'a') + "'");
  EXPECT_EQ(quoted_input("abcdef", '\'', 3), "'abc'... (6 bytes)");
}

TEST(Quoted, CutsOnlyBetweenCharacters) {
  std::string e;
  for (int i = 0; i < 65; ++i) e += "é";
  std::string kept;
  for (int i = 0; i < 64; ++i) kept += "é";
  EXPECT_EQ(quoted_input(e), "'" + kept + "'... (130 bytes)");
}

TEST(Quoted, StaysShortAndHarmlessWhateverTheInput) {
  std::string hostile;
  for (int i = 0; i < 1 << 18; ++i) hostile += "\x1b\a\n\xff\xe2\x80\xae";
  const std::string q = quoted_input(hostile);
  EXPECT_LE(q.size(), 6 * kQuotedChars + 40);
  EXPECT_FALSE(has_control_byte(q));
  EXPECT_EQ(q.find("\xe2\x80\xae"), std::string::npos);
  EXPECT_EQ(q.find('\xff'), std::string::npos);
}

TEST(Printable, EscapesWhatActsOnATerminalButKeepsQuotesAndEscapes) {
  EXPECT_EQ(printable("unknown key \"\\x1b\" in 'a'"), "unknown key \"\\x1b\" in 'a'");
  EXPECT_EQ(printable("last read: '\"ab\xff\x1b"), "last read: '\"ab\\xff\\x1b");
  EXPECT_EQ(printable(std::string(5000, 'm')), std::string(kMessageChars, 'm') + "... (5000 bytes)");
}

}  // namespace
}  // namespace orchid
