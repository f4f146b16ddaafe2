"""The numbered references of a sheet or a package, and the citations written "[n] …".

A step's reference, an input's source and a table's reference carry their citations as
objects (:class:`actions_cli.citations.Ref`, built and checked when their modules are
imported), and so do the scope statements. The references list is the registered documents
the steps, inputs and tables cite, and the paper (which every scope statement cites), in the
registry's order; on the sheet each numbered citation of a listed document is written
"[n] locator" ("[1] Eq. (4a)"), a document named in prose, or one not listed, as it reads.
Plain text cites nothing and is written as it is.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from actions_cli.citations import DOCUMENTS, Cite, Document, Ref, documents_of, registered


def order() -> tuple[Document, ...]:
    """The order of a references list: the registry's own documents, then the seismic codes'
    in the order of their registry (actions_cli.provisions.seismic, each code's document declared
    in its module), then any other registered."""
    from actions_cli.provisions import seismic

    ordered = DOCUMENTS + seismic.documents()
    return ordered + tuple(d for d in registered() if d not in ordered)


@dataclass
class References:
    """The numbered references of one document (a sheet or a package), registry order."""

    documents: list[Document]

    @classmethod
    def of(cls, citations: Iterable[str]) -> References:
        """The documents the citations among ``citations`` cite (plain text cites none)."""
        cited = documents_of(citations)
        # a document outside the registry is a seismic code's, registered when its code was
        # imported: only then is their order asked for (it imports every code module)
        ordered = DOCUMENTS if cited <= set(DOCUMENTS) else order()
        return cls([d for d in ordered if d in cited])

    def number(self, doc: Document) -> int:
        return self.documents.index(doc) + 1

    def _number(self, doc: Document) -> int | None:
        return self.number(doc) if doc in self.documents else None

    def cite(self, text: str) -> str:
        """``text`` as the sheet writes it: each numbered citation "[n] locator"."""
        return text.on_sheet(self._number) if isinstance(text, (Ref, Cite)) else text

    def entries(self) -> list[tuple[int, str]]:
        return [(i + 1, d.citation) for i, d in enumerate(self.documents)]
