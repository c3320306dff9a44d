// Readable text of the FormulaPool's formulas and terms. The text is produced from an explicit
// stack of pieces still to write (a formula of any depth prints without recursion).
#include <initializer_list>
#include <string>
#include <vector>

#include "planner/formula.h"

namespace cohabit::planner {
namespace {

const char* cmp_text(CmpOp op) {
  switch (op) {
    case CmpOp::Eq: return "=";
    case CmpOp::Ne: return "!=";
    case CmpOp::Lt: return "<";
    case CmpOp::Le: return "<=";
    case CmpOp::Gt: return ">";
    case CmpOp::Ge: return ">=";
  }
  return "?";
}

/// Something still to write: a fixed text, a formula (wrapped in parentheses when it is an
/// operand that needs them), a term, or one side of a comparison (named by the other side).
struct Piece {
  enum class Kind : std::uint8_t { Text, Formula, Operand, Term, Side, Argument } kind;
  std::int32_t id = 0;
  std::int32_t other = 0;  ///< Side: the other side's term; Argument: the function
  const char* text = "";
  std::size_t index = 0;  ///< Argument: its position
};

Piece piece_text(const char* s) { return {Piece::Kind::Text, 0, 0, s}; }
Piece piece_formula(FormulaId f) { return {Piece::Kind::Formula, f}; }
Piece piece_operand(FormulaId f) { return {Piece::Kind::Operand, f}; }
Piece piece_term(TermId t) { return {Piece::Kind::Term, t}; }

class Printer {
 public:
  Printer(const FormulaPool& pool, const FormulaPool::Namer& namer) : pool_(pool), namer_(namer) {}

  std::string run(Piece root) {
    todo_.push_back(root);
    while (!todo_.empty()) {
      const Piece p = todo_.back();
      todo_.pop_back();
      switch (p.kind) {
        case Piece::Kind::Text: out_ += p.text; break;
        case Piece::Kind::Formula: expand_formula(p.id); break;
        case Piece::Kind::Operand: expand_operand(p.id); break;
        case Piece::Kind::Term: expand_term(p.id); break;
        case Piece::Kind::Side: {
          const TermNode& n = pool_.term(p.id);
          if (n.op == TermOp::Const) out_ += namer_.value_name(p.other, n.a);
          else expand_term(p.id);
          break;
        }
        case Piece::Kind::Argument: {
          const TermNode& n = pool_.term(p.id);
          if (n.op == TermOp::Const) out_ += namer_.argument_name(p.other, p.index, n.a);
          else expand_term(p.id);
          break;
        }
      }
    }
    return std::move(out_);
  }

 private:
  /// Queues pieces to be written in the order given.
  void then(std::initializer_list<Piece> pieces) {
    for (auto it = pieces.end(); it != pieces.begin();) todo_.push_back(*--it);
  }

  void expand_operand(FormulaId f) {
    const FormulaOp op = pool_.node(f).op;
    if (op == FormulaOp::And || op == FormulaOp::Or || op == FormulaOp::Until || op == FormulaOp::Release)
      then({piece_text("("), piece_formula(f), piece_text(")")});
    else
      then({piece_formula(f)});
  }

  void expand_formula(FormulaId f) {
    const FormulaNode& n = pool_.node(f);
    switch (n.op) {
      case FormulaOp::True: out_ += "true"; break;
      case FormulaOp::False: out_ += "false"; break;
      case FormulaOp::Cmp:
        then({{Piece::Kind::Side, n.a, n.b}, piece_text(" "), piece_text(cmp_text(n.cmp)), piece_text(" "), {Piece::Kind::Side, n.b, n.a}});
        break;
      case FormulaOp::And:
      case FormulaOp::Or: {
        const auto kids = pool_.children(f);
        const char* sep = n.op == FormulaOp::And ? " and " : " or ";
        for (std::size_t i = kids.size(); i-- > 0;) {
          todo_.push_back(piece_operand(kids[i]));
          if (i > 0) todo_.push_back(piece_text(sep));
        }
        break;
      }
      case FormulaOp::Next: then({piece_text("next "), piece_operand(n.a)}); break;
      case FormulaOp::Always: then({piece_text("always "), piece_operand(n.a)}); break;
      case FormulaOp::Eventually: then({piece_text("eventually "), piece_operand(n.a)}); break;
      case FormulaOp::Until: then({piece_operand(n.a), piece_text(" until "), piece_operand(n.b)}); break;
      case FormulaOp::Release: then({piece_operand(n.a), piece_text(" release "), piece_operand(n.b)}); break;
    }
  }

  void expand_term(TermId t) {
    const TermNode& n = pool_.term(t);
    switch (n.op) {
      case TermOp::Const: out_ += std::to_string(n.a); break;
      case TermOp::Slot: out_ += namer_.slot_name(n.a); break;
      case TermOp::Time: out_ += "time"; break;
      case TermOp::Add: then({piece_term(n.a), piece_text(" + "), piece_term(n.b)}); break;
      case TermOp::Sub: {
        const TermOp right = pool_.term(n.b).op;
        if (right == TermOp::Add || right == TermOp::Sub) then({piece_term(n.a), piece_text(" - ("), piece_term(n.b), piece_text(")")});
        else then({piece_term(n.a), piece_text(" - "), piece_term(n.b)});
        break;
      }
      case TermOp::DynSlot: {
        out_ += namer_.function_name(n.a) + "(";
        // Arity is not stored in the node; the namer's problem knows it. We print what the
        // resolver would read.
        const auto* resolver = dynamic_cast<const SlotResolver*>(&namer_);
        const std::size_t k = resolver ? resolver->arity(n.a) : 0;
        const auto args = pool_.term_args(t, k);
        todo_.push_back(piece_text(")"));
        for (std::size_t i = k; i-- > 0;) {
          todo_.push_back({Piece::Kind::Argument, args[i], n.a, "", i});
          if (i > 0) todo_.push_back(piece_text(", "));
        }
        break;
      }
    }
  }

  const FormulaPool& pool_;
  const FormulaPool::Namer& namer_;
  std::vector<Piece> todo_;
  std::string out_;
};

}  // namespace

std::string FormulaPool::term_to_string(TermId t, const Namer& namer) const { return Printer(*this, namer).run(piece_term(t)); }

std::string FormulaPool::to_string(FormulaId f, const Namer& namer) const {
  return Printer(*this, namer).run(piece_formula(f));
}

}  // namespace cohabit::planner
