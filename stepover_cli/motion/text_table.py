"""Numeric tables as text: one row a line, each column with its own printf format."""

from __future__ import annotations

import numpy as np


def format_table(table: np.ndarray, formats: list[str], delimiter: str) -> str:
    """The rows of ``table`` (N, C), the columns formatted with ``formats`` (C printf formats)
    and joined by ``delimiter``, each row ending in a newline: the text ``np.savetxt`` writes,
    formatted in one pass (one template for all rows) instead of row by row."""
    table = np.asarray(table, dtype=float)
    template = delimiter.join(formats) + "\n"
    return (template * len(table)) % tuple(table.ravel().tolist())
