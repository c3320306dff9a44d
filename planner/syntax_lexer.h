// The tokens of the formula language (internal to planner/syntax.cpp): names, integers and
// punctuation, each with the offset of its first character.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "planner/syntax.h"

namespace cohabit::planner {

/// Token kinds. `Bad` is a character outside the language (its whole UTF-8 sequence).
enum class Tok : std::uint8_t {
  End, Name, Int, LParen, RParen, LBracket, RBracket, Comma, Colon, Assign,
  Eq, Ne, Lt, Le, Gt, Ge, Plus, Minus, Arrow, Dot, Bad
};

/// One token.
struct Token {
  Tok kind = Tok::End;
  std::size_t offset = 0;
  std::string text;
};

/// The tokens of `text`, ending with one `End` token at its end.
std::vector<Token> lex(std::string_view text);

/// How an error message names a token: `'x'`, `end of text`, `unexpected character '*'`.
std::string describe(const Token& t);

/// Thrown by TokenCursor::fail and caught by the parse entry points.
struct SyntaxFailure {
  SyntaxError error;
};

/// Reads a token list front to back; the parsers of syntax.cpp and syntax_signatures.cpp build on it.
class TokenCursor {
 public:
  explicit TokenCursor(std::string_view text) : toks_(lex(text)) {}

  [[nodiscard]] const Token& peek() const { return toks_[pos_]; }
  [[nodiscard]] bool at_word(std::string_view w) const { return peek().kind == Tok::Name && peek().text == w; }
  /// The current token, moving past it (never past the End token).
  Token take() { return toks_[pos_ < toks_.size() - 1 ? pos_++ : pos_]; }

  /// Reports `expected WHAT, found T` at `t` (or, for a character outside the language, that character).
  [[noreturn]] void fail(const Token& t, const std::string& expected) const;
  /// Takes a token of kind `k`, or fails expecting `what`.
  void expect(Tok k, const char* what);
  /// Fails unless the text is used up.
  void expect_end(const char* what = "an operator or end of text") const;

 private:
  std::vector<Token> toks_;
  std::size_t pos_ = 0;
};

}  // namespace cohabit::planner
