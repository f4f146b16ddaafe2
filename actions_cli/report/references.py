"""The documents a sheet cites, keyed by how the code cites them, and the numbered list.

The commands write a step's reference as text ("Unified model, Eq. (4a)", "AS 1170.4–2007
Table 6.4 (plateau); Unified model, Sec. 2"). The sheet numbers every document cited and
writes each reference part that opens with a document's name as "[n] …" ("[1] Eq. (4a)"),
with the full citation in the references list at the end. A part that opens with a section
of the paper ("Section 5, Figure 9") cites the paper. Only published documents are listed:
the paper by its title (the copy this tool follows carries no author block, so none is
given) and each standard with its number, edition and amendment.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass


@dataclass(frozen=True)
class Document:
    """A published document: how the code cites it (``names``) and its full citation."""

    key: str
    citation: str
    names: tuple[str, ...]


PAPER = "paper"

DOCUMENTS: tuple[Document, ...] = (
    Document(
        PAPER,
        "A Unified Code Model for Seismic and Impact Actions (paper, cited by its section, equation, figure "
        "and table numbers).",
        ("Unified model",),
    ),
    Document(
        "as1170.4",
        "AS 1170.4–2007, Structural design actions — Part 4: Earthquake actions in Australia. "
        "Standards Australia, 2007, incorporating Amendments 1 and 2 (Amendment 2, 2018). "
        "AS 1170.4:2024 is not implemented.",
        ("AS 1170.4–2007", "AS 1170.4-2007", "AS 1170.4"),
    ),
    Document(
        "as1170.0",
        "AS/NZS 1170.0:2002, Structural design actions — Part 0: General principles. "
        "Standards Australia / Standards New Zealand, 2002.",
        ("AS/NZS 1170.0:2002", "AS/NZS 1170.0"),
    ),
    Document(
        "as1170.1",
        "AS/NZS 1170.1:2002, Structural design actions — Part 1: Permanent, imposed and other actions. "
        "Standards Australia / Standards New Zealand, 2002.",
        ("AS/NZS 1170.1:2002", "AS/NZS 1170.1"),
    ),
    Document(
        "en1991-1-7",
        "EN 1991-1-7:2006+A1:2014, Eurocode 1: Actions on structures — Part 1-7: General actions — "
        "Accidental actions. CEN, 2006, consolidated with Amendment A1 (2014). Annex C is informative; "
        "Table 4.1, Table C.1 and the vehicle stiffness are recommended values (National Annex).",
        ("EN 1991-1-7:2006+A1:2014", "EN 1991-1-7:2006", "EN 1991-1-7"),
    ),
    Document(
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
    ),
    Document(
        "as5100.2",
        "AS 5100.2-2004, Bridge design — Part 2: Design loads. Standards Australia, 2004 "
        "(superseded by AS 5100.2:2017, which is not implemented).",
        ("AS 5100.2-2004", "AS 5100.2"),
    ),
    Document(
        "jcss",
        "Joint Committee on Structural Safety (JCSS), Probabilistic Model Code, 2001.",
        ("JCSS",),
    ),
    Document(
        "nigam-jennings",
        "N. C. Nigam and P. C. Jennings, Calculation of response spectra from strong-motion earthquake "
        "records. Bulletin of the Seismological Society of America 59(2), 909–922, 1969.",
        ("Nigam & Jennings (1969), Bull. Seism. Soc. Am. 59(2), 909–922", "Nigam & Jennings"),
    ),
    Document(
        "clough-penzien",
        "R. W. Clough and J. Penzien, Dynamics of Structures, 2nd ed. McGraw-Hill, New York, 1993.",
        ("Clough & Penzien, Dynamics of Structures, 2nd ed., 1993", "Clough & Penzien"),
    ),
    Document(
        "chopra",
        "A. K. Chopra, Dynamics of Structures: Theory and Applications to Earthquake Engineering, 5th ed. "
        "Pearson, 2017.",
        ("Chopra, Dynamics of Structures, 5th ed., 2017", "Chopra"),
    ),
    Document(
        "biggs",
        "J. M. Biggs, Introduction to Structural Dynamics. McGraw-Hill, New York, 1964.",
        ("Biggs",),
    ),
    Document(
        "roark",
        "W. C. Young, R. G. Budynas and A. M. Sadegh, Roark's Formulas for Stress and Strain, 8th edition. "
        "McGraw-Hill, 2012 (Table 8.1, beams: the support reactions and moments of a point load).",
        ("Roark's Formulas for Stress and Strain, 8th ed.", "Roark's Formulas for Stress and Strain", "Roark"),
    ),
    Document(
        "przemieniecki",
        "J. S. Przemieniecki, Theory of Matrix Structural Analysis. McGraw-Hill, 1968 (the beam element "
        "stiffness and consistent mass matrices).",
        ("Przemieniecki, Theory of Matrix Structural Analysis, 1968", "Przemieniecki"),
    ),
    Document(
        "as4100",
        "AS 4100:2020, Steel structures. Standards Australia, 2020. The steel properties used (E = 200 GPa, "
        "ρ = 7850 kg/m³) are those of AS 4100-1998 Cl 2.2.4, unchanged in the 2020 edition.",
        ("AS 4100:2020", "AS 4100-1998", "AS 4100"),
    ),
    Document(
        "as3600",
        "AS 3600:2018, Concrete structures. Standards Australia, 2018 (Cl 3.1.3, density; Table 3.1.2, "
        "modulus of elasticity of the standard strength grades).",
        ("AS 3600:2018", "AS 3600"),
    ),
)


def _seismic_codes() -> tuple[Document, ...]:
    """The documents of the pluggable seismic codes (provisions.seismic), after the registry above."""
    from actions_cli.provisions import seismic

    return tuple(Document(key, citation, names) for key, citation, names in seismic.documents())


DOCUMENTS = DOCUMENTS + _seismic_codes()
BY_KEY = {d.key: d for d in DOCUMENTS}

_PAPER_SECTION = re.compile(r"^(Section|Sec\.|Figures?) \d")
"""A reference part that opens with a section or figure number alone cites the paper."""
_NAMES = sorted(((n, d) for d in DOCUMENTS for n in d.names), key=lambda x: len(x[0]), reverse=True)


def _opening(part: str) -> tuple[Document | None, str]:
    """The document a reference part opens with, and the rest of the part."""
    for name, doc in _NAMES:
        if part.startswith(name) and (len(part) == len(name) or part[len(name)] in " ,;)"):
            return doc, part[len(name) :].lstrip(" ,")
    if _PAPER_SECTION.match(part):
        return BY_KEY[PAPER], part
    return None, part


def parts(text: str) -> list[str]:
    """A reference split at its top-level "; " (not inside parentheses)."""
    out, depth, start = [], 0, 0
    for i, ch in enumerate(text):
        depth += {"(": 1, ")": -1}.get(ch, 0)
        if depth == 0 and text.startswith("; ", i):
            out.append(text[start:i])
            start = i + 2
    return [*out, text[start:]]


def mentioned(text: str) -> list[Document]:
    """Every document named anywhere in ``text`` (and the paper when a part opens with its
    section), in registry order."""
    found = {d.key for part in parts(text) if (d := _opening(part.strip())[0])}
    for name, doc in _NAMES:
        if re.search(rf"(?<![\w.]){re.escape(name)}(?![\w:.–-])", text):  # not "AS 1170.4:2024"
            found.add(doc.key)
    return [d for d in DOCUMENTS if d.key in found]


@dataclass
class References:
    """The numbered references of one document (a sheet or a package), registry order."""

    documents: list[Document]

    @classmethod
    def of(cls, texts: Iterable[str]) -> References:
        keys = {d.key for t in texts for d in mentioned(t)}
        return cls([d for d in DOCUMENTS if d.key in keys])

    def number(self, doc: Document) -> int:
        return self.documents.index(doc) + 1

    def cite(self, text: str) -> str:
        """``text`` with each part that opens with a listed document written "[n] rest"."""
        cited = []
        for part in parts(text):
            doc, rest = _opening(part.strip())
            if doc is None or doc not in self.documents:
                cited.append(part)
            else:
                cited.append(f"[{self.number(doc)}] {rest}".rstrip())
        return self._inline("; ".join(cited))

    def _inline(self, text: str) -> str:
        """A document named just inside a parenthesis ("(Unified model, Eq. (4a))") as "([n] …)"."""
        for name, doc in _NAMES:
            if doc in self.documents and f"({name}" in text:
                text = re.sub(rf"\({re.escape(name)}(?:, | (?=\w))", f"([{self.number(doc)}] ", text)
        return text

    def entries(self) -> list[tuple[int, str]]:
        return [(i + 1, d.citation) for i, d in enumerate(self.documents)]
