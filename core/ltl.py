"""A small typed LTL formula AST: what the extractor produces and the planner compiles.

Formulas are frozen dataclasses so that they hash, compare and cache. They render three ways:
Unicode for people (implication written ``action ← condition`` as in the method), Spot/LTLf
ASCII for formal-methods tools, and a lifted form in which agent constants become a variable.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

__all__ = [
    "Var",
    "Term",
    "Atom",
    "Not",
    "And",
    "Or",
    "Implies",
    "Next",
    "Until",
    "Always",
    "Eventually",
    "Formula",
    "unicode",
    "spot",
    "lift",
    "substitute",
    "atoms",
    "operators",
]


@dataclass(frozen=True, order=True)
class Var:
    """A variable term, e.g. ``Agent`` in a lifted template."""

    name: str

    def __str__(self) -> str:
        return self.name


Term = str | Var


@dataclass(frozen=True)
class Atom:
    """``name(arg, ...)``: an action (``reach(first_arm, ring)``) or a condition (``visible(roi)``)."""

    name: str
    args: tuple[Term, ...] = ()


@dataclass(frozen=True)
class Not:
    operand: Formula


@dataclass(frozen=True)
class And:
    operands: tuple[Formula, ...]


@dataclass(frozen=True)
class Or:
    operands: tuple[Formula, ...]


@dataclass(frozen=True)
class Implies:
    """``antecedent → consequent``; rendered in Unicode as ``consequent ← antecedent``."""

    antecedent: Formula
    consequent: Formula


@dataclass(frozen=True)
class Next:
    operand: Formula


@dataclass(frozen=True)
class Until:
    left: Formula
    right: Formula


@dataclass(frozen=True)
class Always:
    operand: Formula


@dataclass(frozen=True)
class Eventually:
    operand: Formula


Formula = Atom | Not | And | Or | Implies | Next | Until | Always | Eventually

# Binding strength for parenthesisation: higher binds tighter.
_PRECEDENCE = {
    Atom: 9,
    Not: 8,
    Next: 8,
    Always: 8,
    Eventually: 8,
    Until: 6,
    And: 5,
    Or: 4,
    Implies: 2,
}


def _term(t: Term) -> str:
    return str(t)


def _atom_text(a: Atom, sep: str = ", ") -> str:
    if not a.args:
        return a.name
    return f"{a.name}({sep.join(_term(t) for t in a.args)})"


@dataclass(frozen=True)
class _Syntax:
    """The symbols of one rendering; Unicode writes an implication backwards (``action ← condition``)."""

    not_: str
    next_: str
    always: str
    eventually: str
    and_: str
    or_: str
    until: str
    implies: str
    backwards_implication: bool
    quote_atoms: bool
    arg_sep: str


_UNICODE = _Syntax("¬", "○ ", "□ ", "◇ ", " ∧ ", " ∨ ", " U ", " ← ", True, False, ", ")
_SPOT = _Syntax("!", "X ", "G ", "F ", " & ", " | ", " U ", " -> ", False, True, ",")


def _render(f: Formula, syn: _Syntax) -> str:
    p = _PRECEDENCE[type(f)]

    def wrap(child: Formula, parent_prec: int) -> str:
        text = _render(child, syn)
        if _PRECEDENCE[type(child)] <= parent_prec and not isinstance(child, Atom):
            return f"({text})"
        return text

    match f:
        case Atom():
            text = _atom_text(f, sep=syn.arg_sep)
            return f'"{text}"' if syn.quote_atoms and f.args else text
        case Not(operand):
            return syn.not_ + wrap(operand, p - 1)
        case Next(operand):
            return syn.next_ + wrap(operand, p - 1)
        case Always(operand):
            return syn.always + wrap(operand, p - 1)
        case Eventually(operand):
            return syn.eventually + wrap(operand, p - 1)
        case And(operands):
            return syn.and_.join(wrap(o, p) for o in operands)
        case Or(operands):
            return syn.or_.join(wrap(o, p) for o in operands)
        case Until(left, right):
            return f"{wrap(left, p)}{syn.until}{wrap(right, p)}"
        case Implies(antecedent, consequent):
            first, second = (consequent, antecedent) if syn.backwards_implication else (antecedent, consequent)
            return f"{wrap(first, p)}{syn.implies}{wrap(second, p)}"
    raise TypeError(f"not a formula: {f!r}")


def unicode(f: Formula) -> str:
    """Render for people: ``○ grasp(Agent, ring)``, ``reach(first_arm, ring) ← close_to(ring, first_arm)``."""
    return _render(f, _UNICODE)


def spot(f: Formula) -> str:
    """Render in Spot/LTLf syntax; atoms with arguments are double-quoted propositions."""
    return _render(f, _SPOT)


def map_atoms(f: Formula, fn: Callable[[Atom], Formula]) -> Formula:
    """The formula with every atom replaced by ``fn(atom)``, operators kept."""
    match f:
        case Atom():
            return fn(f)
        case Not(o):
            return Not(map_atoms(o, fn))
        case Next(o):
            return Next(map_atoms(o, fn))
        case Always(o):
            return Always(map_atoms(o, fn))
        case Eventually(o):
            return Eventually(map_atoms(o, fn))
        case And(os):
            return And(tuple(map_atoms(o, fn) for o in os))
        case Or(os):
            return Or(tuple(map_atoms(o, fn) for o in os))
        case Until(a, b):
            return Until(map_atoms(a, fn), map_atoms(b, fn))
        case Implies(a, b):
            return replace(f, antecedent=map_atoms(a, fn), consequent=map_atoms(b, fn))
    raise TypeError(f"not a formula: {f!r}")


def substitute(f: Formula, resolve: Callable[[str], Term]) -> Formula:
    """Replace every constant argument of every atom through ``resolve`` (variables stay)."""
    return map_atoms(f, lambda a: Atom(a.name, tuple(resolve(t) if isinstance(t, str) else t for t in a.args)))


def lift(f: Formula, agents: frozenset[str] | set[str], var: str = "Agent") -> Formula:
    """Replace every agent constant (arm id) in action atoms and conditions by ``Var(var)``."""
    v = Var(var)
    return substitute(f, lambda a: v if a in agents else a)


def atoms(f: Formula) -> list[Atom]:
    """Every atom in the formula, left to right."""
    match f:
        case Atom():
            return [f]
        case Not(o) | Next(o) | Always(o) | Eventually(o):
            return atoms(o)
        case And(os) | Or(os):
            return [a for o in os for a in atoms(o)]
        case Until(a, b):
            return atoms(a) + atoms(b)
        case Implies(a, b):
            return atoms(a) + atoms(b)
    raise TypeError(f"not a formula: {f!r}")


_OP_NAMES = {
    Not: "not",
    And: "and",
    Or: "or",
    Implies: "implies",
    Next: "next",
    Until: "until",
    Always: "always",
    Eventually: "eventually",
}


def operators(f: Formula) -> list[str]:
    """The operator names used in the formula, outermost first, without repeats."""
    seen: list[str] = []

    def go(g: Formula) -> None:
        name = _OP_NAMES.get(type(g))
        if name and name not in seen:
            seen.append(name)
        match g:
            case Not(o) | Next(o) | Always(o) | Eventually(o):
                go(o)
            case And(os) | Or(os):
                for o in os:
                    go(o)
            case Until(a, b) | Implies(a, b):
                go(a)
                go(b)

    go(f)
    return seen
