"""OCR engines: text lines, each with a confidence, found and read in image crops.

An :class:`OcrEngine` takes a batch of crops (RGB uint8) and returns, for each, the text
lines it found: where (a box in the crop), what it reads, and how sure it is (0-1).

* ``rapidocr``: the ``rapidocr-onnxruntime`` package (PP-OCRv4 detection and
  recognition, Apache-2.0; the models ship inside the wheel, nothing is downloaded).
  Each crop goes through the text detector; every line found, in every crop of the
  batch, is then recognised in one batched call.
* ``tesseract``: Debian's ``tesseract-ocr`` through ``pytesseract``, one call a crop
  (its own layout analysis finds the lines); word confidences averaged per line.

Engines load lazily and once per process (:func:`make_engine` caches them).
"""

from __future__ import annotations

import shutil
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from signnav.errors import ConfigError
from signnav.registry import Registry

__all__ = ["ENGINES", "OcrEngine", "RapidOcrEngine", "TesseractEngine", "TextLine",
           "make_engine"]


@dataclass(frozen=True, slots=True)
class TextLine:
    """One line of text found in a crop: its box (x0, y0, x1, y1, crop pixels)."""

    box: tuple[int, int, int, int]
    text: str
    confidence: float


@runtime_checkable
class OcrEngine(Protocol):
    """Finds and reads text lines in each crop of a batch."""

    name: str

    def read(self, crops: Sequence[NDArray[np.uint8]]) -> list[list[TextLine]]: ...


EngineFactory = Callable[[], OcrEngine]
ENGINES: Registry[EngineFactory] = Registry("OCR engine")
_LOADED: dict[str, OcrEngine] = {}
_LOCK = threading.Lock()


def make_engine(name: str) -> OcrEngine:
    """The engine registered as ``name``, loaded once per process."""
    factory = ENGINES.get(name)
    with _LOCK:
        if name not in _LOADED:
            _LOADED[name] = factory()
        return _LOADED[name]


#: Crops are scaled so that their shorter side is at least this (the detector finds
#: lines of 10-40 pixels best) and their longer side at most :data:`_MAX_SIDE`.
_MIN_SIDE = 96
_MAX_SIDE = 640
#: rapidocr's recognition input height (pixels).
_REC_HEIGHT = 48


def _fit(crop: NDArray[np.uint8]) -> tuple[NDArray[np.uint8], float]:
    """``crop`` scaled for the detector, and the factor it was scaled by."""
    import cv2

    h, w = crop.shape[:2]
    k = max(1.0, _MIN_SIDE / max(1, min(h, w)))
    k = min(k, _MAX_SIDE / max(1, max(h, w)))
    if abs(k - 1.0) < 1e-3:
        return crop, 1.0
    size = (max(1, round(w * k)), max(1, round(h * k)))
    out = np.asarray(cv2.resize(crop, size, interpolation=cv2.INTER_CUBIC), dtype=np.uint8)
    return out, k


@ENGINES.register("rapidocr")
class RapidOcrEngine:
    """PP-OCRv4 detection and recognition through ``rapidocr-onnxruntime``."""

    name = "rapidocr"

    def __init__(self, threads: int = 1) -> None:
        try:
            from rapidocr_onnxruntime import RapidOCR
        except ImportError:
            raise ConfigError("--perception ocr:engine=rapidocr needs the rapidocr-onnxruntime "
                              "package: pip install rapidocr-onnxruntime (or 'signnav[ocr]')"
                              ) from None
        import logging

        logging.getLogger("RapidOCR").setLevel(logging.WARNING)
        self._ocr: Any = RapidOCR(intra_op_num_threads=threads, inter_op_num_threads=threads,
                                  det_limit_type="max", det_limit_side_len=_MAX_SIDE,
                                  print_verbose=False)

    def read(self, crops: Sequence[NDArray[np.uint8]]) -> list[list[TextLine]]:
        found: list[list[tuple[tuple[int, int, int, int], NDArray[np.uint8]]]] = []
        for crop in crops:
            lines: list[tuple[tuple[int, int, int, int], NDArray[np.uint8]]] = []
            if crop.size and min(crop.shape[:2]) >= 4:
                img, k = _fit(np.ascontiguousarray(crop[:, :, ::-1]))  # the models take BGR
                boxes, _ = self._ocr.text_det(img)
                quads = [] if boxes is None else _top_down(boxes)
                pieces = self._ocr.get_crop_img_list(
                    img, [np.asarray(q, dtype=np.float32) for q in quads])
                for quad, piece in zip(quads, pieces, strict=True):
                    if piece.size == 0:
                        continue
                    xs, ys = quad[:, 0] / k, quad[:, 1] / k
                    lines.append(((int(xs.min()), int(ys.min()), int(np.ceil(xs.max())),
                                   int(np.ceil(ys.max()))), piece))
            found.append(lines)
        pieces = [p for lines in found for _, p in lines]
        texts: list[tuple[str, float]] = []
        if pieces:
            result, _ = self._ocr.text_rec(pieces)
            texts = [(str(t), float(c)) for t, c in result]
        out: list[list[TextLine]] = []
        i = 0
        for lines in found:
            row = []
            for box, _ in lines:
                text, conf = texts[i]
                i += 1
                if text.strip():
                    row.append(TextLine(box, text.strip(), conf))
            out.append(row)
        return out


def _top_down(boxes: NDArray[np.floating]) -> list[NDArray[np.floating]]:
    """Detected quadrilaterals in reading order: top to bottom, then left to right."""
    quads = [np.asarray(b, dtype=np.float64) for b in boxes]
    return sorted(quads, key=lambda q: (round(float(q[:, 1].mean()) / 12), float(q[:, 0].min())))


@ENGINES.register("tesseract")
class TesseractEngine:
    """Tesseract 5 through ``pytesseract`` (one process a crop, LSTM engine)."""

    name = "tesseract"

    def __init__(self) -> None:
        try:
            import pytesseract
        except ImportError:
            raise ConfigError("--perception ocr:engine=tesseract needs pytesseract (pip install "
                              "pytesseract) and Debian's tesseract-ocr (apt-get install "
                              "tesseract-ocr)") from None
        if shutil.which("tesseract") is None:
            raise ConfigError("--perception ocr:engine=tesseract needs the tesseract program: "
                              "apt-get install tesseract-ocr")
        self._tess: Any = pytesseract

    def read(self, crops: Sequence[NDArray[np.uint8]]) -> list[list[TextLine]]:
        out: list[list[TextLine]] = []
        for crop in crops:
            if not crop.size or min(crop.shape[:2]) < 4:
                out.append([])
                continue
            img, k = _fit(np.ascontiguousarray(crop))
            data = self._tess.image_to_data(img, config="--psm 6",
                                            output_type=self._tess.Output.DICT)
            lines: dict[tuple[int, int, int], list[int]] = {}
            for i, word in enumerate(data["text"]):
                if str(word).strip() and float(data["conf"][i]) >= 0:
                    key = (data["block_num"][i], data["par_num"][i], data["line_num"][i])
                    lines.setdefault(key, []).append(i)
            row = []
            for key in sorted(lines):
                idx = lines[key]
                x0 = min(data["left"][i] for i in idx) / k
                y0 = min(data["top"][i] for i in idx) / k
                x1 = max(data["left"][i] + data["width"][i] for i in idx) / k
                y1 = max(data["top"][i] + data["height"][i] for i in idx) / k
                text = " ".join(str(data["text"][i]).strip() for i in idx)
                conf = float(np.mean([float(data["conf"][i]) for i in idx])) / 100.0
                row.append(TextLine((int(x0), int(y0), int(x1), int(y1)), text, conf))
            out.append(row)
        return out
