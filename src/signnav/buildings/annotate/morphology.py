"""The scikit-image operations annotation uses, typed (scikit-image's are not)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["skeleton", "watershed"]


def skeleton(mask: NDArray[np.bool_]) -> NDArray[np.bool_]:
    """The 8-connected one-pixel skeleton of ``mask`` (Zhang-Suen thinning)."""
    from skimage.morphology import skeletonize

    out: NDArray[np.bool_] = np.asarray(skeletonize(mask),  # type: ignore[no-untyped-call]
                                        dtype=np.bool_)
    return out


def watershed(height: NDArray[np.float64], markers: NDArray[np.int32],
              mask: NDArray[np.bool_]) -> NDArray[np.int32]:
    """Markers flooded over ``mask`` in order of ``height`` (4-connected)."""
    from skimage.segmentation import watershed as flood

    out: NDArray[np.int32] = np.asarray(
        flood(height, markers, mask=mask, connectivity=1),  # type: ignore[no-untyped-call]
        dtype=np.int32)
    return out
