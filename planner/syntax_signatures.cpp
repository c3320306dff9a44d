// The formula language's declarations: action, function and definition signatures
// (`robot-clean(r: room)`, `dirt(room)`) and agenda entries (`go(livingroom)`), and its reserved words.
#include <array>

#include "planner/syntax.h"
#include "planner/syntax_lexer.h"

namespace cohabit::planner {
namespace {

constexpr std::array<std::string_view, 16> kKeywords = {
    "and", "or", "not", "implies", "forall", "exists", "in", "always",
    "eventually", "next", "until", "release", "true", "false", "time", "sense"};

/// After a name: nothing, or `(item, item, ...)` with at least one item, then the end of the text.
template <typename Item>
void argument_list(TokenCursor& c, const Item& item) {
  if (c.peek().kind != Tok::LParen) {
    c.expect_end("'(' or end of text");
    return;
  }
  c.take();
  for (;;) {
    item();
    if (c.peek().kind != Tok::Comma) break;
    c.take();
  }
  c.expect(Tok::RParen, "',' or ')'");
  c.expect_end("end of text");
}

SignatureSyntax signature(TokenCursor& c) {
  SignatureSyntax sig;
  const Token& t = c.peek();
  if (t.kind != Tok::Name || is_keyword(t.text)) c.fail(t, "a name");
  sig.name = t.text;
  sig.name_offset = t.offset;
  c.take();
  argument_list(c, [&] {
    const Token& a = c.peek();
    if (a.kind != Tok::Name || is_keyword(a.text)) c.fail(a, "a parameter");
    SignatureSyntax::Param p;
    p.offset = a.offset;
    c.take();
    if (c.peek().kind == Tok::Colon || c.peek().kind == Tok::Minus) {
      c.take();
      const Token& ty = c.peek();
      if (ty.kind != Tok::Name || is_keyword(ty.text)) c.fail(ty, "a type name");
      p.name = a.text;
      p.type = ty.text;
      c.take();
    } else {
      p.type = a.text;
    }
    sig.params.push_back(std::move(p));
  });
  return sig;
}

InstanceSyntax instance(TokenCursor& c) {
  InstanceSyntax in;
  const Token& t = c.peek();
  if (t.kind != Tok::Name || is_keyword(t.text)) c.fail(t, "an action name");
  in.name = t.text;
  c.take();
  argument_list(c, [&] {
    const Token& a = c.peek();
    if (a.kind != Tok::Name && a.kind != Tok::Int) c.fail(a, "an object name");
    in.args.push_back(a.text);
    in.arg_offsets.push_back(a.offset);
    c.take();
  });
  return in;
}

/// Runs one parse; a failure becomes the result's error.
template <typename Result, typename Fn>
Result parse_with(std::string_view text, Fn fn) {
  Result r;
  try {
    TokenCursor c(text);
    fn(c, r);
  } catch (const SyntaxFailure& f) {
    r.error = f.error;
  }
  return r;
}

}  // namespace

bool is_keyword(std::string_view word) {
  for (auto k : kKeywords)
    if (k == word) return true;
  return false;
}

SignatureParse parse_signature(std::string_view text) {
  return parse_with<SignatureParse>(text, [](TokenCursor& c, SignatureParse& r) { r.signature = signature(c); });
}

InstanceParse parse_instance(std::string_view text) {
  return parse_with<InstanceParse>(text, [](TokenCursor& c, InstanceParse& r) { r.instance = instance(c); });
}

}  // namespace cohabit::planner
