"""The published documents a sheet may cite, and a reference to one of them as a value.

A formula, a step, an input's source or a table names its source with a :class:`Ref`, built
when its module is imported and checked there: ``Ref(AS1170_4, "Table 6.4 (plateau)")`` cites
a registered :class:`Document` at a locator (a table, an equation, a clause). Its text is how
the sheet writes it in full ("AS 1170.4–2007 Table 6.4 (plateau)", in JSON and the terminal);
on a sheet with a numbered references list it is written "[n] Table 6.4 (plateau)". A reference
of several parts ("A; B") is :func:`Refs`; a reference with prose around a citation
("Rayleigh–Ritz (Przemieniecki, …)") is a :class:`Cite` of text and Refs. The sheet's
references list is the documents of the Refs its steps, inputs and tables carry, and the paper:
no text is searched for document names (but a user's own, :func:`given_reference`).

Both are ``str`` (their full text), so a reference reads and compares as text wherever it is
shown (two Refs of the same text are equal); joining one to text with ``+`` keeps its
citations (an f-string does not: it gives plain text, which cites nothing).

Only published documents are registered: the paper by its title (the copy this tool follows
carries no author block, so none is given) and each standard with its number, edition and
amendment. This module imports nothing of the package: every layer may cite.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from typing import Any


@dataclass(frozen=True)
class Document:
    """A published document: its key, its full citation (the references list) and the names a
    reference writes it by (``names[0]`` unless a Ref says otherwise), with the separator
    between the name and the locator ("Unified model, Eq. (4a)"; "AS 1170.4–2007 Table 6.4")."""

    key: str
    citation: str
    names: tuple[str, ...]
    sep: str = " "

    def __reduce__(self) -> tuple[Any, ...]:  # one object per document, across processes too
        return (document, (self.key,))


PAPER = Document(
    "paper",
    "A Unified Code Model for Seismic and Impact Actions (paper, cited by its section, equation, figure "
    "and table numbers).",
    ("Unified model",),
    ", ",
)

AS1170_4 = Document(
    "as1170.4",
    "AS 1170.4–2007, Structural design actions — Part 4: Earthquake actions in Australia. "
    "Standards Australia, 2007, incorporating Amendments 1 and 2 (Amendment 2, 2018). "
    "AS 1170.4:2024 is not implemented.",
    ("AS 1170.4–2007", "AS 1170.4-2007", "AS 1170.4"),
)

AS1170_0 = Document(
    "as1170.0",
    "AS/NZS 1170.0:2002, Structural design actions — Part 0: General principles. "
    "Standards Australia / Standards New Zealand, 2002.",
    ("AS/NZS 1170.0:2002", "AS/NZS 1170.0"),
)

AS1170_1 = Document(
    "as1170.1",
    "AS/NZS 1170.1:2002, Structural design actions — Part 1: Permanent, imposed and other actions. "
    "Standards Australia / Standards New Zealand, 2002.",
    ("AS/NZS 1170.1:2002", "AS/NZS 1170.1"),
)

EN1991_1_7 = Document(
    "en1991-1-7",
    "EN 1991-1-7:2006+A1:2014, Eurocode 1: Actions on structures — Part 1-7: General actions — "
    "Accidental actions. CEN, 2006, consolidated with Amendment A1 (2014). Annex C is informative; "
    "Table 4.1, Table C.1 and the vehicle stiffness are recommended values (National Annex).",
    ("EN 1991-1-7:2006+A1:2014", "EN 1991-1-7:2006", "EN 1991-1-7"),
)

AASHTO_LRFD = Document(
    "aashto",
    "AASHTO LRFD Bridge Design Specifications, Article 3.6.5 (Vehicular collision force). American "
    "Association of State Highway and Transportation Officials; 6th edition (2012) and later, and "
    "editions before the 6th where a sheet says so.",
    (
        "AASHTO LRFD Bridge Design Specifications (6th edition, 2012, and later)",
        "AASHTO LRFD Bridge Design Specifications (editions before the 6th, 2012)",
        "AASHTO LRFD 3.6.5 vehicle collision, 6th edition (2012) and later",
        "AASHTO LRFD 3.6.5 vehicle collision, editions before the 6th of 2012",
        "AASHTO LRFD Bridge Design Specifications",
        "AASHTO LRFD",
    ),
    ", ",
)

AS5100_2 = Document(
    "as5100.2",
    "AS 5100.2-2004, Bridge design — Part 2: Design loads. Standards Australia, 2004 "
    "(superseded by AS 5100.2:2017, which is not implemented).",
    ("AS 5100.2-2004", "AS 5100.2"),
)

JCSS = Document(
    "jcss",
    "Joint Committee on Structural Safety (JCSS), Probabilistic Model Code, 2001.",
    ("JCSS",),
)

NIGAM_JENNINGS = Document(
    "nigam-jennings",
    "N. C. Nigam and P. C. Jennings, Calculation of response spectra from strong-motion earthquake "
    "records. Bulletin of the Seismological Society of America 59(2), 909–922, 1969.",
    ("Nigam & Jennings (1969), Bull. Seism. Soc. Am. 59(2), 909–922", "Nigam & Jennings"),
)

CLOUGH_PENZIEN = Document(
    "clough-penzien",
    "R. W. Clough and J. Penzien, Dynamics of Structures, 2nd ed. McGraw-Hill, New York, 1993.",
    ("Clough & Penzien, Dynamics of Structures, 2nd ed., 1993", "Clough & Penzien"),
    ", ",
)

CHOPRA = Document(
    "chopra",
    "A. K. Chopra, Dynamics of Structures: Theory and Applications to Earthquake Engineering, 5th ed. Pearson, 2017.",
    ("Chopra, Dynamics of Structures, 5th ed., 2017", "Chopra"),
    ", ",
)

BIGGS = Document(
    "biggs",
    "J. M. Biggs, Introduction to Structural Dynamics. McGraw-Hill, New York, 1964.",
    ("Biggs",),
)

ROARK = Document(
    "roark",
    "W. C. Young, R. G. Budynas and A. M. Sadegh, Roark's Formulas for Stress and Strain, 8th edition. "
    "McGraw-Hill, 2012 (Table 8.1, beams: the support reactions and moments of a point load).",
    ("Roark's Formulas for Stress and Strain, 8th ed.", "Roark's Formulas for Stress and Strain", "Roark"),
    ", ",
)

PRZEMIENIECKI = Document(
    "przemieniecki",
    "J. S. Przemieniecki, Theory of Matrix Structural Analysis. McGraw-Hill, 1968 (the beam element "
    "stiffness and consistent mass matrices).",
    ("Przemieniecki, Theory of Matrix Structural Analysis, 1968", "Przemieniecki"),
    ", ",
)

AS4100 = Document(
    "as4100",
    "AS 4100:2020, Steel structures. Standards Australia, 2020. The steel properties used (E = 200 GPa, "
    "ρ = 7850 kg/m³) are those of AS 4100-1998 Cl 2.2.4, unchanged in the 2020 edition.",
    ("AS 4100:2020", "AS 4100-1998", "AS 4100"),
    ", ",
)

AS3600 = Document(
    "as3600",
    "AS 3600:2018, Concrete structures. Standards Australia, 2018 (Cl 3.1.3, density; Table 3.1.2, "
    "modulus of elasticity of the standard strength grades).",
    ("AS 3600:2018", "AS 3600"),
)


DOCUMENTS: tuple[Document, ...] = (
    PAPER,
    AS1170_4,
    AS1170_0,
    AS1170_1,
    EN1991_1_7,
    AASHTO_LRFD,
    AS5100_2,
    JCSS,
    NIGAM_JENNINGS,
    CLOUGH_PENZIEN,
    CHOPRA,
    BIGGS,
    ROARK,
    PRZEMIENIECKI,
    AS4100,
    AS3600,
)
"""The documents of this registry, in the order of a references list. A seismic code's standard
is declared in the code's own module (:func:`register`) and listed after these."""

BY_KEY: dict[str, Document] = {d.key: d for d in DOCUMENTS}
"""Every registered document by key: this registry's and those :func:`register` added."""


def document(key: str) -> Document:
    """The registered document ``key``."""
    return BY_KEY[key]


@lru_cache(maxsize=1)
def _named_pattern() -> re.Pattern:
    """A registered document's name in a text (not "AS 1170.4" in "AS 1170.4:2024"): a locator or
    a text segment that names one must be a Ref instead (checked when a Ref or Cite is built)."""
    return re.compile(
        "|".join(
            rf"(?<![\w.]){re.escape(n)}(?![\w:.–-])"
            for n in sorted({n for d in BY_KEY.values() for n in d.names}, key=len, reverse=True)
        )
    )


def register(doc: Document) -> Document:
    """Register a document declared in the module that cites it (a seismic code's standard, in
    its module under provisions/seismic/), before that module builds its Refs; its key and its
    names must be its own. The references list puts such documents after this registry's, in
    the order their owner lists them (actions_cli.provisions.seismic.documents)."""
    if BY_KEY.get(doc.key) is doc:
        return doc
    if doc.key in BY_KEY:
        raise ValueError(f"register: the key {doc.key!r} is another document's")
    taken = {n for d in BY_KEY.values() for n in d.names} & set(doc.names)
    if taken:
        raise ValueError(f"register: {sorted(taken)} already name another document")
    BY_KEY[doc.key] = doc
    _named_pattern.cache_clear()
    return doc


def registered() -> tuple[Document, ...]:
    """Every registered document: this registry's, then those registered since, in that order."""
    return tuple(BY_KEY.values())


def _names_other(text: str, doc: Document | None) -> str | None:
    for m in _named_pattern().finditer(text):
        if doc is None or m.group(0) not in doc.names:
            return m.group(0)
    return None


class Ref(str):
    """A citation of a registered document at a locator ("Table 6.4 (plateau)", "Eq. (4a)",
    "Cl 6.2.1"; "" cites the document as a whole).

    ``name`` is the name its text writes (one of the document's names; "" for a paper's section
    cited alone, "Section 5, Figure 9"), ``sep`` what stands between name and locator.
    ``numbered=False`` names the document in prose ("Biggs' generalised SDOF"): it is listed
    among the references, and the sheet writes it as it reads, without "[n]".
    """

    document: Document
    locator: str
    name: str
    sep: str
    numbered: bool

    def __new__(
        cls,
        document: Document,
        locator: str = "",
        *,
        name: str | None = None,
        sep: str | None = None,
        numbered: bool = True,
    ) -> Ref:
        if not isinstance(document, Document) or BY_KEY.get(document.key) is not document:
            raise TypeError(f"Ref: {document!r} is not a registered document (actions_cli.citations)")
        if not isinstance(locator, str) or locator != locator.strip() or "\n" in locator:
            raise ValueError(f"Ref: locator {locator!r} must be one line of text without surrounding blanks")
        name = document.names[0] if name is None else name
        if name not in document.names and not (name == "" and document is PAPER and locator):
            raise ValueError(f"Ref: {name!r} is not a name of {document.key} ({', '.join(document.names)})")
        if (other := _names_other(locator, document)) is not None:
            raise ValueError(
                f"Ref: the locator {locator!r} names a document ({other!r}): cite it with a Ref of its own"
            )
        if any(locator.startswith(n) for n in document.names):
            raise ValueError(f"Ref: the locator {locator!r} repeats the document's name")
        sep = (document.sep if locator and name else "") if sep is None else sep
        if sep not in ("", " ", ", ") or (sep and not (locator and name)):
            raise ValueError(f"Ref: separator {sep!r} between {name!r} and {locator!r}")
        self = super().__new__(cls, f"{name}{sep}{locator}")
        for attr, value in (("document", document), ("locator", locator), ("name", name), ("sep", sep)):
            object.__setattr__(self, attr, value)
        object.__setattr__(self, "numbered", numbered)
        return self

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("a Ref is immutable")

    def __getnewargs_ex__(self) -> tuple[tuple[Any, ...], dict[str, Any]]:
        return (self.document, self.locator), {"name": self.name, "sep": self.sep, "numbered": self.numbered}

    def __repr__(self) -> str:
        return f"Ref({self.document.key}, {self.locator!r})" + ("" if self.numbered else ".in_prose()")

    @property
    def segments(self) -> tuple[str | Ref, ...]:
        return (self,)

    def plus(self, text: str) -> Ref:
        """The same citation with ``text`` added to its locator ("Cl 3.1.2" + " (modal form)")."""
        locator = f"{self.locator}{text}" if self.locator else text.lstrip()
        return Ref(
            self.document, locator, name=self.name, sep=None if not self.locator else self.sep, numbered=self.numbered
        )

    def in_prose(self) -> Ref:
        """The same citation named in prose: listed, written as it reads (no "[n]")."""
        return Ref(self.document, self.locator, name=self.name, sep=self.sep, numbered=False)

    @property
    def documents(self) -> tuple[Document, ...]:
        return (self.document,)

    def on_sheet(self, number: Callable[[Document], int | None]) -> str:
        """As a sheet writes it: "[n] locator" (``number`` gives n, or None when the document is
        not on the sheet's list), or its text when it is named in prose."""
        n = number(self.document) if self.numbered else None
        return str(self) if n is None else f"[{n}] {self.locator}".rstrip()

    def __add__(self, other: str) -> Cite:  # type: ignore[override]
        return Cite(self, other)

    def __radd__(self, other: str) -> Cite:
        return Cite(other, self)


class Cite(str):
    """A reference of text and citations, written one after the other: its text is theirs
    joined ("Mode-acceleration method (" + Ref(CLOUGH_PENZIEN, …) + ")"). Plain text in it may
    name no registered document (a Ref does)."""

    segments: tuple[str | Ref, ...]

    def __new__(cls, *segments: str) -> Cite:
        flat: list[str | Ref] = []
        for s in segments:
            if not isinstance(s, str):
                raise TypeError(f"Cite: {s!r} is not text or a Ref")
            for part in s.segments if isinstance(s, (Ref, Cite)) else (str(s),):
                if not part:
                    continue
                if not isinstance(part, Ref) and flat and not isinstance(flat[-1], Ref):
                    flat[-1] = flat[-1] + part
                else:
                    flat.append(part)
        for part in flat:
            if not isinstance(part, Ref) and (name := _names_other(part, None)) is not None:
                raise ValueError(f"Cite: the text {part!r} names a document ({name!r}): cite it with a Ref")
        self = super().__new__(cls, "".join(flat))
        object.__setattr__(self, "segments", tuple(flat))
        return self

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("a Cite is immutable")

    def __getnewargs__(self) -> tuple[str | Ref, ...]:
        return self.segments

    def __repr__(self) -> str:
        return f"Cite{self.segments!r}"

    @property
    def documents(self) -> tuple[Document, ...]:
        return tuple(s.document for s in self.segments if isinstance(s, Ref))

    def in_prose(self) -> Cite:
        """The same text with every citation named in prose (see :meth:`Ref.in_prose`)."""
        return Cite(*(s.in_prose() if isinstance(s, Ref) else s for s in self.segments))

    def on_sheet(self, number: Callable[[Document], int | None]) -> str:
        return "".join(s.on_sheet(number) if isinstance(s, Ref) else s for s in self.segments)

    def __add__(self, other: str) -> Cite:  # type: ignore[override]
        return Cite(self, other)

    def __radd__(self, other: str) -> Cite:
        return Cite(other, self)


def Refs(*parts: str) -> Cite:
    """A reference of several parts, written "A; B"."""
    out: list[str] = []
    for i, part in enumerate(parts):
        out += ["; ", part] if i else [part]
    return Cite(*out)


def documents_of(texts: Any) -> set[Document]:
    """The documents the Refs among ``texts`` cite (plain text cites none)."""
    return {d for t in texts if isinstance(t, (Ref, Cite)) for d in t.documents}


def given_reference(text: str) -> str:
    """A reference the user wrote in the input (a custom code load's ``reference:``): a Ref of
    the registered document its text opens with (one of its names, then a blank, a comma or the
    end: "AS/NZS 1170.1 Cl 3.8"; one of this module's registry, not a seismic code's, which is
    registered only where its code is used), else the text as written, which cites nothing. The one place a
    reference is read from text: the user's own, which no code can carry as an object."""
    for doc in DOCUMENTS:  # this registry's: the same whatever else this process has imported
        for name in sorted(doc.names, key=len, reverse=True):
            rest = text[len(name) :]
            if text.startswith(name) and (not rest or rest[0] in " ,"):
                locator = rest.lstrip(" ,")
                try:
                    return Ref(doc, locator, name=name, sep=rest[: len(rest) - len(locator)])
                except ValueError:  # the rest names another document: keep the user's text as it is
                    return text
    return text


def uncited_name(text: str) -> str | None:
    """A registered document's name in plain text (not a Ref or Cite), or None: such a text
    names a document without citing it (it was built with an f-string, which drops its Refs).
    The sheet checks its references with it when the tests run."""
    return None if isinstance(text, (Ref, Cite)) else _names_other(text, None)
