"""Why a decision was made, in words and numbers a person can check.

Three things a reader of a result asks, answered from the result, the map and the decision
layer's configuration alone (no re-grounding):

- which rule of the decision layer decided ("semantic conflict 1.00 > 0.85 (δc): reject"),
  with the rules checked before it and the thresholds to mark on each risk bar;
- what each finding is about: the mention's words, the objects it concerns and, for a name the
  map lacks, the nearest name it has ("no "stove"; there is an oven");
- what tells clarification candidates apart (only the room, properties and distance that differ).

Findings are read from the result's typed findings (codes and data, never the English).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Literal

from trustnav.config import DecisionConfig
from trustnav.decision import RiskScores, overall_risk
from trustnav.findings import Code, Flag
from trustnav.map.index import MapIndex
from trustnav.results import Candidate, Decision, PlanResult

Score = Literal["ambiguity", "hallucination", "semantic_conflict", "overall"]
Threshold = Literal["delta_a", "delta_h", "delta_c", "tau_e", "tau_c"]
FindingKind = Literal["ambiguity", "hallucination", "semantic_conflict", "refused", "note"]

SCORE_WORDS: dict[Score, str] = {
    "ambiguity": "ambiguity",
    "hallucination": "hallucination",
    "semantic_conflict": "semantic conflict",
    "overall": "overall risk",
}
THRESHOLD_SYMBOLS: dict[Threshold, str] = {
    "delta_a": "δa",
    "delta_h": "δh",
    "delta_c": "δc",
    "tau_e": "τe",
    "tau_c": "τc",
}


@dataclass(frozen=True)
class Rule:
    """One row of the paper's decision equation: ``score > threshold`` (or ``<=``) decides."""

    score: Score
    above: bool
    threshold: Threshold
    decision: Decision


RULES: tuple[Rule, ...] = (
    Rule("hallucination", True, "delta_h", "reject"),
    Rule("semantic_conflict", True, "delta_c", "reject"),
    Rule("ambiguity", True, "delta_a", "clarify"),
    Rule("overall", False, "tau_e", "execute"),
    Rule("overall", False, "tau_c", "clarify"),
    Rule("overall", True, "tau_c", "reject"),
)
"""In the paper's order; the first that holds decides (the last always holds when reached)."""


_FIELD_DOCSTRINGS = {"use_attribute_docstrings": True}
"""For the service's OpenAPI document: a field's docstring is its description (pydantic reads this
setting from a plain dataclass; nothing here imports pydantic)."""


@dataclass(frozen=True, slots=True)
class Check:
    """A rule as applied to one result: the numbers, and whether it decided."""

    score: Score
    value: float
    comparison: Literal[">", "≤"]
    threshold: Threshold
    threshold_value: float
    decision: Decision
    held: bool
    text: str


@dataclass(frozen=True, slots=True)
class Mark:
    """A threshold to draw on a risk bar, and the decision past it."""

    threshold: Threshold
    symbol: str
    value: float
    decision: Decision


@dataclass(frozen=True, slots=True)
class Finding:
    """One finding about one mention, with the objects it concerns."""

    __pydantic_config__ = _FIELD_DOCSTRINGS

    kind: FindingKind
    mention: str | None
    """The mention's words, when the finding names them."""
    text: str
    objects: list[str] = field(default_factory=list)
    """Ids the finding is about: the candidates, or the objects in conflict."""
    suggestion: str | None = None
    """For a missing name: "there is an oven"."""
    suggested: list[str] = field(default_factory=list)
    """Ids of the suggested kind."""


@dataclass(frozen=True, slots=True)
class Choice:
    """A clarification candidate and what tells it apart from the others."""

    id: str
    label: str


@dataclass(frozen=True, slots=True)
class Explanation:
    """Why: the deciding rule, the rules before it, the bar marks, the findings, the choices."""

    __pydantic_config__ = _FIELD_DOCSTRINGS

    decision: Decision
    rule: str
    """e.g. "semantic conflict 1.00 > 0.85 (δc): reject"."""
    checks: list[Check]
    overridden: str | None
    """Set when the planner or the plan check changed the rules' decision."""
    marks: dict[Score, list[Mark]]
    findings: list[Finding]
    choices: list[Choice]


def explain(result: PlanResult, index: MapIndex, config: DecisionConfig) -> Explanation:
    checks = apply_rules(result, config)
    decided = checks[-1]
    overridden = None
    rule = decided.text
    if decided.decision != result.decision:
        refused = [f.text for f in result_flags(result) if f.finding.code is Code.PLAN_REFUSED]
        overridden = refused[0] if refused else f"the planner answered {result.decision}"
        rule = f"{decided.text}, then {overridden}: {result.decision}"
    return Explanation(
        decision=result.decision,
        rule=rule,
        checks=checks,
        overridden=overridden,
        marks=threshold_marks(config),
        findings=read_findings(result, index),
        choices=distinguish(result.candidates, index),
    )


def apply_rules(result: PlanResult, config: DecisionConfig) -> list[Check]:
    """The rules in order up to and including the one that decides."""
    risk = result.risk
    scores = RiskScores(risk.ambiguity, risk.hallucination, risk.semantic_conflict)
    values: dict[Score, float] = {
        "ambiguity": scores.ambiguity,
        "hallucination": scores.hallucination,
        "semantic_conflict": scores.semantic_conflict,
        "overall": overall_risk(scores, config),
    }
    checks: list[Check] = []
    for rule in RULES:
        value = values[rule.score]
        limit = float(getattr(config, rule.threshold))
        held = value > limit if rule.above else value <= limit
        checks.append(_check(rule, value, limit, held))
        if held:
            break
    return checks


def _check(rule: Rule, value: float, limit: float, held: bool) -> Check:
    above = rule.above == held  # the comparison that is true of the numbers
    comparison: Literal[">", "≤"] = ">" if above else "≤"
    shown, shown_limit = _numbers(value, limit)
    text = f"{SCORE_WORDS[rule.score]} {shown} {comparison} {shown_limit}"
    if held:
        text += f" ({THRESHOLD_SYMBOLS[rule.threshold]}): {rule.decision}"
    return Check(
        score=rule.score,
        value=value,
        comparison=comparison,
        threshold=rule.threshold,
        threshold_value=limit,
        decision=rule.decision,
        held=held,
        text=text,
    )


def _numbers(value: float, limit: float) -> tuple[str, str]:
    """Two decimals, or as many more as it takes for unequal numbers not to print equal."""
    for places in (2, 3, 4):
        shown, shown_limit = f"{value:.{places}f}", f"{limit:.{places}f}"
        if shown != shown_limit or value == limit:
            break
    return shown, shown_limit


def threshold_marks(config: DecisionConfig) -> dict[Score, list[Mark]]:
    marks: dict[Score, list[Mark]] = {score: [] for score in SCORE_WORDS}
    for rule in RULES:
        value = float(getattr(config, rule.threshold))
        mark = Mark(
            threshold=rule.threshold,
            symbol=THRESHOLD_SYMBOLS[rule.threshold],
            value=value,
            decision=rule.decision,
        )
        if all(m.threshold != rule.threshold for m in marks[rule.score]):
            marks[rule.score].append(mark)
    return marks


# --- findings ---------------------------------------------------------------------------

SUGGESTION_CUTOFF = 65.0
"""rapidfuzz ratio (0-100) below which no existing name is offered: "stove" / "oven" is 67,
"piano" / "plant" is 60 (a spelling neighbour, not a stand-in)."""
_ABSENT_OBJECTS = (Code.ABSENT_KIND, Code.ABSENT_VARIANT)


def result_flags(result: PlanResult) -> tuple[Flag, ...]:
    """The result's typed findings; a planner that reports words only gets them as notes."""
    if result.findings:
        return result.findings
    return tuple(Flag.reported("note", text) for text in result.risk.flags)


def read_findings(result: PlanResult, index: MapIndex) -> list[Finding]:
    """The result's findings, one per flag, with the objects each one is about."""
    findings = []
    for flag in result_flags(result):
        found = flag.finding
        kind: FindingKind = "refused" if found.code is Code.PLAN_REFUSED else flag.kind
        words = found.mention or found.data.get("words") or found.data.get("kind")
        objects = [i for i in dict.fromkeys(found.objects) if i in index.objects]
        finding = Finding(kind=kind, mention=words, text=flag.text, objects=objects)
        if kind == "semantic_conflict" and words:
            named = objects_named(found.data.get("kind") or words, index)
            finding = replace(finding, objects=named or objects)
        if found.code in _ABSENT_OBJECTS and words:
            nearest = nearest_kind(words, index)
            if nearest is not None:
                finding = replace(
                    finding,
                    suggestion=f"there is {_article(nearest)} {nearest}",
                    suggested=objects_named(nearest, index),
                )
        if kind == "ambiguity" and not objects:
            finding = replace(finding, objects=[c.id for c in result.candidates])
        findings.append(finding)
    return findings


def _kind_name(object_type: str) -> str:
    from trustnav.language.text import words_of_label

    return " ".join(words_of_label(object_type))


def objects_named(words: str, index: MapIndex) -> list[str]:
    """Ids of the kinds ``words`` names: same last word (or a synonym of it), and every other
    word of the kind said too ("fridge" names refrigerator; "rack" does not name shoe rack)."""
    from trustnav.language.lexicon import synonym_words
    from trustnav.language.text import words_of_label

    said = words_of_label(words)
    if not said:
        return []
    heads = {said[-1], *synonym_words(said[-1])}
    found: list[str] = []
    for object_type, ids in index.by_type.items():
        kind = words_of_label(object_type)
        if kind and kind[-1] in heads and set(kind[:-1]) <= set(said[:-1]):
            found.extend(ids)
    return list(dict.fromkeys(found))


def nearest_kind(words: str, index: MapIndex) -> str | None:
    """The map's kind name closest in spelling to ``words`` (rapidfuzz), if any is close enough."""
    from rapidfuzz import fuzz, process

    names = sorted({_kind_name(t) for t in index.by_type})
    best = process.extractOne(
        _kind_name(words), names, scorer=fuzz.ratio, score_cutoff=SUGGESTION_CUTOFF
    )
    return None if best is None else str(best[0])


def _article(name: str) -> str:
    return "an" if name[:1].lower() in "aeiou" else "a"


# --- clarification choices ------------------------------------------------------------


def distinguish(candidates: Sequence[Candidate], index: MapIndex) -> list[Choice]:
    """Label each candidate with only what differs among them (kind, room, properties), then
    its distance; a person choosing between two brown wooden chairs learns nothing from
    "brown, wood"."""
    if not candidates:
        return []
    features = [_features(c, index) for c in candidates]
    names = list(dict.fromkeys(name for f in features for name in f))
    varying = [n for n in names if len({f.get(n) for f in features}) > 1]
    choices = []
    for candidate, feature in zip(candidates, features, strict=True):
        parts = [feature[n] for n in varying if n in feature]
        parts.append(f"{candidate.distance:.1f} m away")
        choices.append(Choice(id=candidate.id, label=" · ".join(parts)))
    return choices


def _features(candidate: Candidate, index: MapIndex) -> dict[str, str]:
    features = {"kind": candidate.type.replace("_", " "), "room": candidate.room}
    entry = index.objects.get(candidate.id)
    for name, value in entry.properties if entry else ():
        features[f"property {name}"] = (
            f"{name} {value}" if isinstance(value, int | float) else str(value)
        )
    return features


def answer_matched(before: PlanResult, after: PlanResult) -> bool:
    """False when an answer left the same question with the same candidates: it matched nothing."""
    if after.decision != "clarify" or before.decision != "clarify":
        return True
    return [c.id for c in after.candidates] != [c.id for c in before.candidates]
