"""The constraint checker: every sentence checked against the domain's language constraints.

``check(doc, analyzer)`` fills the diagnostics of an analysed document; :data:`CATALOGUE` holds
every rule with its id, severity, message template, explanation and examples. The editor uses
:class:`core.session.AnalysisSession`, which re-checks only what an edit touched.
"""

from __future__ import annotations

from core.check.document import Checker, ConditionProblem, check, checker_for
from core.check.rules import CATALOGUE, Rule

__all__ = ["CATALOGUE", "Rule", "check", "Checker", "checker_for", "ConditionProblem"]
