"""The words of one language, loaded once into a :class:`Lexicon` of look-up tables.

The word lists are data (:mod:`trustnav.language.english`); this module turns them into sets
and dicts built once, so that classifying a word is a look-up, never a scan of a list. Rules
that decide what a word does live with the parser; only the words live here.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from types import ModuleType

from trustnav.language import english

Phrase = tuple[str, ...]


class LexiconError(ValueError):
    """A language module lacks a table the parser needs."""


@dataclass(frozen=True)
class Lexicon:
    """Every word list of one language (the upper-case names of its data module, lower-cased),
    and the look-ups derived from them."""

    determiners_definite: frozenset[str]
    determiners_indefinite: frozenset[str]
    quantifiers_all: frozenset[str]
    number_words: Mapping[str, int]
    ordinal_words: Mapping[str, int]
    units: frozenset[str]
    prepositions: frozenset[str]
    room_prepositions: frozenset[str]
    conjunctions: frozenset[str]
    pronouns_anaphoric: frozenset[str]
    pronouns_other: frozenset[str]
    robot_words: frozenset[str]
    robot_names: frozenset[str]
    negations: frozenset[str]
    exclusion_phrases: Mapping[Phrase, str]
    exception_words: frozenset[str]
    filler: frozenset[str]
    navigation_verbs: frozenset[str]
    purpose_verbs: frozenset[str]
    sequence_cues: frozenset[str]
    sequence_ordinal_adverbs: frozenset[str]
    first_cues: frozenset[str]
    any_order_words: frozenset[str]
    nearest_words: frozenset[str]
    farthest_words: frozenset[str]
    near_words: frozenset[str]
    kind_synonyms: tuple[tuple[str, ...], ...]
    room_synonyms: tuple[tuple[str, ...], ...]
    room_nouns: frozenset[str]
    room_generic: frozenset[str]
    room_empty_modifiers: frozenset[str]
    household_nouns: frozenset[str]
    known_compounds: tuple[str, ...]
    adjective_classes: Mapping[str, frozenset[str]]
    adjective_canonical: Mapping[str, str]
    comparatives: Mapping[str, tuple[str, int]]
    adjective_endings: tuple[str, ...]
    plural_only: frozenset[str]
    order_words_unread: tuple[tuple[str, ...], ...]
    uses: tuple[tuple[frozenset[str], tuple[str, ...]], ...]
    value_ranks: Mapping[str, Mapping[str, int]]
    value_families: Mapping[str, frozenset[str]]
    factual_attributes: frozenset[str]
    common_typos: Mapping[str, str]
    other_adjectives: frozenset[str]
    property_name_classes: Mapping[str, str]
    positional_nouns: frozenset[str]
    cancel_phrases: tuple[tuple[str, ...], ...]
    cancel_takes_object: frozenset[tuple[str, ...]]
    cancel_confirmations: frozenset[tuple[str, ...]]
    cancel_at_end: tuple[tuple[str, ...], ...]
    skip_words: frozenset[str]
    avoid_phrases: tuple[tuple[str, ...], ...]
    statement_subjects: frozenset[str]
    hedges: frozenset[str]
    copulas: frozenset[str]
    statement_openers: tuple[tuple[str, ...], ...]
    request_markers: frozenset[str]
    wishes: frozenset[str]
    participles_of_going: frozenset[str]
    verbs_of_doing: frozenset[str]
    chore_particles: frozenset[str]
    subordinators: frozenset[str]
    predicate_starts: frozenset[str]
    verb_nouns: frozenset[str]
    building_parts: frozenset[str]
    exclusive_values: tuple[frozenset[str], ...]
    homophones: Mapping[str, str]
    not_sub_kind_modifiers: frozenset[str]
    sub_kinds: Mapping[str, str]
    other_known_words: frozenset[str]
    correction_phrases: tuple[tuple[str, ...], ...]
    question_openers: frozenset[str]
    which_words: frozenset[str]
    wh_words: frozenset[str]
    so_you_asks: frozenset[str]
    so_you_fillers: frozenset[str]
    addressing: frozenset[str]
    idioms: Mapping[tuple[str, ...], str]
    participles_of_chores: frozenset[str]
    wondering: frozenset[str]
    checking_whether: frozenset[str]
    looking_verbs: frozenset[str]
    auxiliaries: frozenset[str]
    frequency_adverbs: frozenset[str]
    irregular_past: frozenset[str]
    report_words: frozenset[str]
    time_nouns: frozenset[str]
    time_lead_ins: frozenset[str]
    until_last: frozenset[str]
    times_when_bare: frozenset[str]
    carrying_verbs: frozenset[str]
    keeping_verbs: frozenset[str]
    unit_scales: Mapping[str, tuple[str, float]]
    measure_tolerance: float
    pair_references: Mapping[str, int]
    measure_comparisons: tuple[tuple[str, ...], ...]
    direction_words: frozenset[str]
    dictated_marks: Mapping[str, str]
    letter_names: Mapping[str, str]
    condition_openers: tuple[tuple[str, ...], ...]
    conditional_choices: tuple[tuple[str, ...], ...]
    floor_names: Mapping[str, tuple[tuple[str, ...], ...]]
    parts_of_things: frozenset[str]
    state_words: frozenset[str]
    abbreviations: Mapping[str, str]
    defects: frozenset[str]
    small_parts: frozenset[str]
    speech_verbs: frozenset[str]
    dropping_verbs: frozenset[str]
    list_item_words: frozenset[str]
    text_speak: Mapping[str, str]
    to_after: frozenset[str]
    its_before: frozenset[str]
    sign_off_closings: tuple[str, ...]
    sign_off_closes_alone: frozenset[str]
    sign_off_lines: tuple[str, ...]
    family_words: frozenset[str]
    people_words: frozenset[str]
    relay_links: frozenset[str]
    subject_lines: frozenset[str]
    placeholders: frozenset[str]
    polite_frames: frozenset[str]
    asked_people: frozenset[str]
    phonetic_letters: Mapping[str, str]

    adjective_class_of: Mapping[str, str] = field(init=False)
    """A word and its canonical form -> the first attribute class listing either."""
    synonyms_of: Mapping[str, frozenset[str]] = field(init=False)
    """A one-word kind -> its other one-word synonyms."""
    known_words: frozenset[str] = field(init=False)
    """Every word some table gives a job: never read as a typo or a mishearing of another."""
    noun_parts: frozenset[str] = field(init=False)
    """Words of household compounds ("espresso" machine): nouns, even where a map lacks them."""
    cancel_by_first: Mapping[str, tuple[Phrase, ...]] = field(init=False)
    cancel_at_end_by_first: Mapping[str, tuple[Phrase, ...]] = field(init=False)
    avoid_by_first: Mapping[str, tuple[Phrase, ...]] = field(init=False)
    condition_openers_by_first: Mapping[str, tuple[Phrase, ...]] = field(init=False)
    conditional_choices_by_first: Mapping[str, tuple[Phrase, ...]] = field(init=False)
    measure_comparisons_by_first: Mapping[str, tuple[Phrase, ...]] = field(init=False)
    exclusion_by_first: Mapping[str, tuple[Phrase, ...]] = field(init=False)
    order_words_unread_by_first: Mapping[str, tuple[Phrase, ...]] = field(init=False)
    idioms_by_first: Mapping[str, tuple[Phrase, ...]] = field(init=False)
    """First word -> the phrases it starts, in table order: one look-up per token."""

    @classmethod
    def from_module(cls, data: ModuleType) -> Lexicon:
        """The lexicon of a data module such as :mod:`trustnav.language.english`."""
        tables = {}
        for f in fields(cls):
            if f.init:
                name = f.name.upper()
                if not hasattr(data, name):
                    raise LexiconError(f"{data.__name__} lacks the table {name}: add it")
                tables[f.name] = getattr(data, name)
        return cls(**tables)

    def __post_init__(self) -> None:
        derived = {
            "adjective_class_of": self._adjective_class_table(),
            "synonyms_of": self._synonym_table(),
            "noun_parts": frozenset().union(
                {w for p in self.known_compounds for w in p.split()},
                {w for g in self.kind_synonyms for p in g for w in p.split()},
                self.household_nouns,
            ),
            "cancel_by_first": _by_first_word(self.cancel_phrases),
            "cancel_at_end_by_first": _by_first_word(self.cancel_at_end),
            "avoid_by_first": _by_first_word(self.avoid_phrases),
            "condition_openers_by_first": _by_first_word(self.condition_openers),
            "conditional_choices_by_first": _by_first_word(self.conditional_choices),
            "measure_comparisons_by_first": _by_first_word(self.measure_comparisons),
            "order_words_unread_by_first": _by_first_word(self.order_words_unread),
            "exclusion_by_first": _by_first_word(
                tuple(sorted(self.exclusion_phrases, key=len, reverse=True))
            ),
            "idioms_by_first": _by_first_word(tuple(self.idioms)),
        }
        for name, value in derived.items():
            object.__setattr__(self, name, value)
        object.__setattr__(self, "known_words", self._known_words())

    def canonical_adjective(self, word: str) -> str:
        return self.adjective_canonical.get(word, word)

    def adjective_class(self, word: str) -> str | None:
        """The attribute ("color", "material", "size", "shape") an adjective describes, if known."""
        return self.adjective_class_of.get(self.adjective_canonical.get(word, word))

    def is_postmodifier(self, word: str) -> bool:
        """Words that qualify a noun placed before them in a type name: "bed_double", "lamp_floor"."""
        return (
            self.adjective_class(word) is not None
            or word in self.other_adjectives
            or word in self.room_nouns
            or word in self.positional_nouns
        )

    def synonym_words(self, word: str) -> frozenset[str]:
        """One-word synonyms of ``word`` ("television" -> "tv", "telly")."""
        return self.synonyms_of.get(word, frozenset())

    def _adjective_class_table(self) -> dict[str, str]:
        table: dict[str, str] = {}
        for name, words in self.adjective_classes.items():
            for word in words:
                table.setdefault(word, name)
                table.setdefault(self.canonical_adjective(word), name)
        return table

    def _synonym_table(self) -> dict[str, frozenset[str]]:
        found: dict[str, set[str]] = {}
        for group in self.kind_synonyms:
            single = {p for p in group if " " not in p}
            for word in single:
                found.setdefault(word, set()).update(single)
        return {word: frozenset(words - {word}) for word, words in found.items()}

    def _known_words(self) -> frozenset[str]:
        return frozenset().union(
            self.determiners_definite,
            self.determiners_indefinite,
            self.quantifiers_all,
            self.number_words,
            self.ordinal_words,
            self.prepositions,
            self.conjunctions,
            self.pronouns_anaphoric,
            self.pronouns_other,
            self.negations,
            self.filler,
            self.navigation_verbs,
            self.purpose_verbs,
            self.sequence_cues,
            self.sequence_ordinal_adverbs,
            self.first_cues,
            self.any_order_words,
            self.nearest_words,
            self.farthest_words,
            self.near_words,
            self.room_nouns,
            self.room_generic,
            self.household_nouns,
            self.other_adjectives,
            *self.adjective_classes.values(),
            self.adjective_canonical,
            {w for p in self.known_compounds for w in p.split()},
            {w for g in self.kind_synonyms for p in g for w in p.split()},
            {w for g in self.room_synonyms for p in g for w in p.split()},
            {w for table in (self.cancel_phrases, self.cancel_at_end) for p in table for w in p},
            {w for p in self.avoid_phrases for w in p},
            self.skip_words,
            self.statement_subjects,
            self.request_markers,
            self.wishes,
            self.hedges,
            self.subordinators,
            self.predicate_starts,
            self.other_known_words,
            {w for p in self.correction_phrases for w in p},
            self.question_openers,
            self.auxiliaries,
            self.frequency_adverbs,
            self.time_nouns,
            {w for p in self.idioms for w in p},
            self.placeholders,
            self.state_words - {"on", "off", "open"},
        )


def _by_first_word(phrases: tuple[Phrase, ...]) -> dict[str, tuple[Phrase, ...]]:
    found: dict[str, list[Phrase]] = {}
    for phrase in phrases:
        found.setdefault(phrase[0], []).append(phrase)
    return {word: tuple(starting) for word, starting in found.items()}


ENGLISH = Lexicon.from_module(english)
"""The lexicon the parser reads English with."""

canonical_adjective = ENGLISH.canonical_adjective
adjective_class = ENGLISH.adjective_class
is_postmodifier = ENGLISH.is_postmodifier
synonym_words = ENGLISH.synonym_words

# Names that grounding/, bench/ and the ordering code still import; they move to ENGLISH with them.
BUILDING_PARTS = ENGLISH.building_parts
CHORE_PARTICLES = ENGLISH.chore_particles
EXCLUSIVE_VALUES = ENGLISH.exclusive_values
FACTUAL_ATTRIBUTES = ENGLISH.factual_attributes
NAVIGATION_VERBS = ENGLISH.navigation_verbs
NOT_SUB_KIND_MODIFIERS = ENGLISH.not_sub_kind_modifiers
OTHER_ADJECTIVES = ENGLISH.other_adjectives
PARTICIPLES_OF_GOING = ENGLISH.participles_of_going
PREDICATE_STARTS = ENGLISH.predicate_starts
ROBOT_WORDS = ENGLISH.robot_words
ROOM_GENERIC = ENGLISH.room_generic
ROOM_PREPOSITIONS = ENGLISH.room_prepositions
SUB_KINDS = ENGLISH.sub_kinds
VALUE_FAMILIES = ENGLISH.value_families
COMPARATIVES = ENGLISH.comparatives
VALUE_RANKS = ENGLISH.value_ranks
