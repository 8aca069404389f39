"""A figure of the report with its caption: what it shows and which paper claim it checks."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Optional

if TYPE_CHECKING:  # annotation only: matplotlib loads when a figure is drawn
    from matplotlib.figure import Figure


@dataclass(frozen=True)
class FigureOutput:
    """A figure of the report. ``key`` is the file stem (``fig05_rootlocus_height``);
    ``paper_figure`` the paper's figure number (None for figures the paper does not have);
    ``shows`` says what is drawn, ``checks`` which paper claim it checks. ``figure`` is closed
    after it is written."""

    key: str
    paper_figure: Optional[int]
    title: str
    figure: Figure
    shows: str
    checks: str
