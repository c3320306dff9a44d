// The formula language's lexer: names (with the hyphen rule of planner/syntax.h), integers and
// punctuation.
#include "planner/syntax_lexer.h"

#include <cctype>

namespace cohabit::planner {
namespace {

bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

}  // namespace

std::vector<Token> lex(std::string_view s) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    Token& t = out.emplace_back();
    t.offset = i;
    if (name_start(c)) {
      std::size_t j = i + 1;
      while (j < s.size()) {
        if (name_char(s[j])) {
          ++j;
        } else if (s[j] == '-' && j + 1 < s.size() && std::isalpha(static_cast<unsigned char>(s[j + 1]))) {
          j += 2;
        } else {
          break;
        }
      }
      t.kind = Tok::Name;
      t.text = std::string(s.substr(i, j - i));
      i = j;
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      std::size_t j = i;
      while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
      t.kind = Tok::Int;
      t.text = std::string(s.substr(i, j - i));
      i = j;
    } else {
      auto two = [&](char next) { return i + 1 < s.size() && s[i + 1] == next; };
      std::size_t len = 1;
      switch (c) {
        case '(': t.kind = Tok::LParen; break;
        case ')': t.kind = Tok::RParen; break;
        case '[': t.kind = Tok::LBracket; break;
        case ']': t.kind = Tok::RBracket; break;
        case ',': t.kind = Tok::Comma; break;
        case '.': t.kind = Tok::Dot; break;
        case '+': t.kind = Tok::Plus; break;
        case ':':
          t.kind = two('=') ? Tok::Assign : Tok::Colon;
          len = two('=') ? 2 : 1;
          break;
        case '=':
          t.kind = Tok::Eq;
          len = two('=') ? 2 : 1;
          break;
        case '!':
          t.kind = two('=') ? Tok::Ne : Tok::Bad;
          len = two('=') ? 2 : 1;
          break;
        case '<':
          t.kind = two('=') ? Tok::Le : Tok::Lt;
          len = two('=') ? 2 : 1;
          break;
        case '>':
          t.kind = two('=') ? Tok::Ge : Tok::Gt;
          len = two('=') ? 2 : 1;
          break;
        case '-':
          t.kind = two('>') ? Tok::Arrow : Tok::Minus;
          len = two('>') ? 2 : 1;
          break;
        default:
          t.kind = Tok::Bad;
          // A non-ASCII character: report all of its UTF-8 bytes, not a broken first byte.
          while (i + len < s.size() && (static_cast<unsigned char>(s[i + len]) & 0xC0) == 0x80) ++len;
          break;
      }
      t.text.assign(s.data() + i, len);
      i += len;
    }
  }
  Token end;
  end.kind = Tok::End;
  end.offset = s.size();
  out.push_back(end);
  return out;
}

std::string describe(const Token& t) {
  if (t.kind == Tok::End) return "end of text";
  if (t.kind == Tok::Bad) return "unexpected character '" + t.text + "'";
  return "'" + t.text + "'";
}

namespace {

std::string hint(const std::string& bad) {
  if (bad == "!") return " (write 'not' or '!=')";
  if (bad == "&") return " (write 'and')";
  if (bad == "|") return " (write 'or')";
  return "";
}

}  // namespace

void TokenCursor::fail(const Token& t, const std::string& expected) const {
  // A character outside the language is the error, whatever was expected there.
  if (t.kind == Tok::Bad) throw SyntaxFailure{{t.offset, describe(t) + hint(t.text)}};
  throw SyntaxFailure{{t.offset, "expected " + expected + ", found " + describe(t)}};
}

void TokenCursor::expect(Tok k, const char* what) {
  if (peek().kind != k) fail(peek(), what);
  take();
}

void TokenCursor::expect_end(const char* what) const {
  if (peek().kind != Tok::End) fail(peek(), what);
}

}  // namespace cohabit::planner
