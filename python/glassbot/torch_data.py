"""DatagenDataset: DatagenStream as a torch IterableDataset (imports torch)."""
from __future__ import annotations

import torch.utils.data

from .datagen import DatagenStream


class DatagenDataset(DatagenStream, torch.utils.data.IterableDataset):
    """A DatagenStream that torch.utils.data.DataLoader runs in iterable mode: with
    num_workers = n, worker k renders the indices start + k, start + k + n, ..."""
