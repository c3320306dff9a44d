#include "planner/syntax.h"

#include <array>
#include <cctype>
#include <stdexcept>

namespace cohabit::planner {
namespace {

constexpr std::array<std::string_view, 16> kKeywords = {
    "and", "or", "not", "implies", "forall", "exists", "in", "always",
    "eventually", "next", "until", "release", "true", "false", "time", "sense"};

enum class Tok : std::uint8_t {
  End, Name, Int, LParen, RParen, LBracket, RBracket, Comma, Colon, Assign,
  Eq, Ne, Lt, Le, Gt, Ge, Plus, Minus, Arrow, Dot, Bad
};

struct Token {
  Tok kind = Tok::End;
  std::size_t offset = 0;
  std::string text;
};

bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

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

struct Failure {
  SyntaxError error;
};

std::string describe(const Token& t) {
  if (t.kind == Tok::End) return "end of text";
  if (t.kind == Tok::Bad) return "unexpected character '" + t.text + "'";
  return "'" + t.text + "'";
}

class Parser {
 public:
  explicit Parser(std::string_view text) : toks_(lex(text)) {}

  const Token& peek() const { return toks_[pos_]; }
  bool at_word(std::string_view w) const { return peek().kind == Tok::Name && peek().text == w; }
  Token take() { return toks_[pos_ < toks_.size() - 1 ? pos_++ : pos_]; }

  [[noreturn]] void fail(const Token& t, const std::string& expected) const {
    // A character outside the language is the error, whatever was expected there.
    if (t.kind == Tok::Bad) throw Failure{{t.offset, describe(t) + hint(t.text)}};
    throw Failure{{t.offset, "expected " + expected + ", found " + describe(t)}};
  }
  static std::string hint(const std::string& bad) {
    if (bad == "!") return " (write 'not' or '!=')";
    if (bad == "&") return " (write 'and')";
    if (bad == "|") return " (write 'or')";
    return "";
  }
  void expect(Tok k, const char* what) {
    if (peek().kind != k) fail(peek(), what);
    take();
  }
  void expect_end(const char* what = "an operator or end of text") {
    if (peek().kind != Tok::End) fail(peek(), what);
  }

  static std::unique_ptr<Syntax> node(Syntax::Kind k, std::size_t off) {
    auto n = std::make_unique<Syntax>();
    n->kind = k;
    n->offset = off;
    return n;
  }
  static std::unique_ptr<Syntax> binary(Syntax::Kind k, std::unique_ptr<Syntax> l, std::unique_ptr<Syntax> r) {
    auto n = node(k, l->offset);
    n->kids.push_back(std::move(l));
    n->kids.push_back(std::move(r));
    return n;
  }

  std::unique_ptr<Syntax> formula() {
    if (at_word("forall") || at_word("exists")) return quant();
    return implies();
  }

  std::unique_ptr<Syntax> quant() {
    const Token kw = take();
    auto n = node(kw.text == "forall" ? Syntax::Kind::Forall : Syntax::Kind::Exists, kw.offset);
    for (;;) {
      const Token& v = peek();
      if (v.kind != Tok::Name || is_keyword(v.text)) fail(v, "a variable name after '" + kw.text + "'");
      n->vars.push_back(v.text);
      n->var_offsets.push_back(v.offset);
      take();
      if (peek().kind != Tok::Comma) break;
      take();
    }
    if (at_word("in")) {
      take();
      const Token& ty = peek();
      if (ty.kind != Tok::Name || is_keyword(ty.text)) fail(ty, "a type name after 'in'");
      n->type_name = ty.text;
      n->type_offset = ty.offset;
      take();
    }
    if (peek().kind != Tok::Colon && peek().kind != Tok::Dot) fail(peek(), "':' after the quantified variables");
    take();
    n->kids.push_back(formula());
    return n;
  }

  std::unique_ptr<Syntax> implies() {
    auto l = disjunction();
    if (at_word("implies") || peek().kind == Tok::Arrow) {
      take();
      auto r = (at_word("forall") || at_word("exists")) ? quant() : implies();
      return binary(Syntax::Kind::Implies, std::move(l), std::move(r));
    }
    return l;
  }

  std::unique_ptr<Syntax> nary(Syntax::Kind kind, const char* word, std::unique_ptr<Syntax> (Parser::*sub)()) {
    auto first = (this->*sub)();
    if (!at_word(word)) return first;
    auto n = node(kind, first->offset);
    n->kids.push_back(std::move(first));
    while (at_word(word)) {
      take();
      if (at_word("forall") || at_word("exists")) {
        n->kids.push_back(quant());
        break;
      }
      n->kids.push_back((this->*sub)());
    }
    return n;
  }

  std::unique_ptr<Syntax> disjunction() { return nary(Syntax::Kind::Or, "or", &Parser::conjunction); }
  std::unique_ptr<Syntax> conjunction() { return nary(Syntax::Kind::And, "and", &Parser::temporal); }

  std::unique_ptr<Syntax> temporal() {
    auto l = unary();
    if (at_word("until") || at_word("release")) {
      const bool until = peek().text == "until";
      take();
      auto r = temporal();
      return binary(until ? Syntax::Kind::Until : Syntax::Kind::Release, std::move(l), std::move(r));
    }
    return l;
  }

  std::unique_ptr<Syntax> unary() {
    static constexpr std::pair<std::string_view, Syntax::Kind> ops[] = {
        {"not", Syntax::Kind::Not}, {"always", Syntax::Kind::Always},
        {"eventually", Syntax::Kind::Eventually}, {"next", Syntax::Kind::Next}};
    for (const auto& [word, kind] : ops) {
      if (at_word(word)) {
        const Token t = take();
        auto n = node(kind, t.offset);
        n->kids.push_back(unary());
        return n;
      }
    }
    if (at_word("forall") || at_word("exists")) return quant();
    return comparison();
  }

  std::unique_ptr<Syntax> comparison() {
    auto l = sum();
    Syntax::Kind k;
    switch (peek().kind) {
      case Tok::Eq: k = Syntax::Kind::Eq; break;
      case Tok::Ne: k = Syntax::Kind::Ne; break;
      case Tok::Lt: k = Syntax::Kind::Lt; break;
      case Tok::Le: k = Syntax::Kind::Le; break;
      case Tok::Gt: k = Syntax::Kind::Gt; break;
      case Tok::Ge: k = Syntax::Kind::Ge; break;
      default: return l;
    }
    take();
    auto r = sum();
    return binary(k, std::move(l), std::move(r));
  }

  std::unique_ptr<Syntax> sum() {
    auto l = negation();
    while (peek().kind == Tok::Plus || peek().kind == Tok::Minus) {
      const bool plus = take().kind == Tok::Plus;
      auto r = negation();
      l = binary(plus ? Syntax::Kind::Add : Syntax::Kind::Sub, std::move(l), std::move(r));
    }
    return l;
  }

  std::unique_ptr<Syntax> negation() {
    if (peek().kind == Tok::Minus) {
      const Token t = take();
      auto n = node(Syntax::Kind::Negate, t.offset);
      n->kids.push_back(negation());
      return n;
    }
    return primary();
  }

  std::unique_ptr<Syntax> primary() {
    const Token& t = peek();
    if (t.kind == Tok::Int) {
      auto n = node(Syntax::Kind::Int, t.offset);
      try {
        n->value = std::stoll(t.text);
      } catch (const std::out_of_range&) {
        throw Failure{{t.offset, "integer '" + t.text + "' is too large"}};
      }
      if (n->value > 1'000'000'000) throw Failure{{t.offset, "integer '" + t.text + "' is too large"}};
      take();
      return n;
    }
    if (t.kind == Tok::LParen || t.kind == Tok::LBracket) {
      const Tok close = t.kind == Tok::LParen ? Tok::RParen : Tok::RBracket;
      take();
      auto inner = formula();
      expect(close, close == Tok::RParen ? "')'" : "']'");
      return inner;
    }
    if (t.kind == Tok::Name) {
      if (is_keyword(t.text) && t.text != "true" && t.text != "false" && t.text != "time")
        fail(t, "a term or formula");
      const Token name = take();
      if (peek().kind == Tok::LParen) {
        auto n = node(Syntax::Kind::Call, name.offset);
        n->text = name.text;
        take();
        if (peek().kind == Tok::RParen) fail(peek(), "an argument");
        for (;;) {
          n->kids.push_back(formula());
          if (peek().kind == Tok::Comma) {
            take();
            continue;
          }
          expect(Tok::RParen, "',' or ')'");
          break;
        }
        return n;
      }
      auto n = node(Syntax::Kind::Name, name.offset);
      n->text = name.text;
      return n;
    }
    fail(t, "a term or formula");
  }

  SignatureSyntax signature() {
    SignatureSyntax sig;
    const Token& t = peek();
    if (t.kind != Tok::Name || is_keyword(t.text)) fail(t, "a name");
    sig.name = t.text;
    sig.name_offset = t.offset;
    take();
    if (peek().kind == Tok::LParen) {
      take();
      for (;;) {
        const Token& a = peek();
        if (a.kind != Tok::Name || is_keyword(a.text)) fail(a, "a parameter");
        SignatureSyntax::Param p;
        p.offset = a.offset;
        take();
        if (peek().kind == Tok::Colon || (peek().kind == Tok::Minus)) {
          take();
          const Token& ty = peek();
          if (ty.kind != Tok::Name || is_keyword(ty.text)) fail(ty, "a type name");
          p.name = a.text;
          p.type = ty.text;
          take();
        } else {
          p.type = a.text;
        }
        sig.params.push_back(std::move(p));
        if (peek().kind == Tok::Comma) {
          take();
          continue;
        }
        expect(Tok::RParen, "',' or ')'");
        break;
      }
      expect_end("end of text");
    } else {
      expect_end("'(' or end of text");
    }
    return sig;
  }

  InstanceSyntax instance() {
    InstanceSyntax in;
    const Token& t = peek();
    if (t.kind != Tok::Name || is_keyword(t.text)) fail(t, "an action name");
    in.name = t.text;
    take();
    if (peek().kind == Tok::LParen) {
      take();
      for (;;) {
        const Token& a = peek();
        if (a.kind != Tok::Name && a.kind != Tok::Int) fail(a, "an object name");
        in.args.push_back(a.text);
        in.arg_offsets.push_back(a.offset);
        take();
        if (peek().kind == Tok::Comma) {
          take();
          continue;
        }
        expect(Tok::RParen, "',' or ')'");
        break;
      }
      expect_end("end of text");
    } else {
      expect_end("'(' or end of text");
    }
    return in;
  }

  std::vector<Token> toks_;
  std::size_t pos_ = 0;
};

}  // namespace

bool is_keyword(std::string_view word) {
  for (auto k : kKeywords)
    if (k == word) return true;
  return false;
}

ParseResult parse_expression(std::string_view text) {
  ParseResult r;
  try {
    Parser p(text);
    r.tree = p.formula();
    p.expect_end();
  } catch (const Failure& f) {
    r.tree.reset();
    r.error = f.error;
  }
  return r;
}

EffectParse parse_effect(std::string_view text) {
  EffectParse r;
  try {
    Parser p(text);
    r.effect.target = p.primary();
    if (r.effect.target->kind != Syntax::Kind::Name && r.effect.target->kind != Syntax::Kind::Call)
      throw Failure{{r.effect.target->offset, "expected a state variable to assign to"}};
    p.expect(Tok::Assign, "':=' after the assigned variable");
    r.effect.value = p.formula();
    p.expect_end();
  } catch (const Failure& f) {
    r.effect = {};
    r.error = f.error;
  }
  return r;
}

namespace {

/// Runs one parse; a failure becomes the result's error.
template <typename Result, typename Fn>
Result parse_with(std::string_view text, Fn fn) {
  Result r;
  try {
    Parser p(text);
    fn(p, r);
  } catch (const Failure& f) {
    r.error = f.error;
  }
  return r;
}

}  // namespace

SignatureParse parse_signature(std::string_view text) {
  return parse_with<SignatureParse>(text, [](Parser& p, SignatureParse& r) { r.signature = p.signature(); });
}

InstanceParse parse_instance(std::string_view text) {
  return parse_with<InstanceParse>(text, [](Parser& p, InstanceParse& r) { r.instance = p.instance(); });
}

}  // namespace cohabit::planner
