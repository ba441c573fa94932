"""Serve a DeepEnsemble through ONNX Runtime or OpenVINO (CPU): the loop's default inference backend.

Eager torch pays a per-operator dispatch cost that dominates at batch 1 (10-16 ms per stereo pair on one core
here); the same graph exported to ONNX and run by onnxruntime's CPU provider costs a fraction of that, with the
same outputs up to float rounding (tests/test_serving.py pins the difference).

The exported graph takes the uint8 NHWC batches the renderer produces and does the normalisation itself, so
the served call is one `session.run` per step for all egos. It returns the per-path means and variances in
metres (the eq. 7 mixture is taken in float64 numpy, as in `DeepEnsemble.estimate`) and the concatenated path
embeddings z (what `perception.ood` reads).

Engines and precision (`BACKENDS`): the default ``auto`` serves batches below `BIG_BATCH` pairs (one ego, a
few) with ONNX Runtime in fp32 (the eager outputs to float rounding) and big batches (dozens of egos in one step)
with OpenVINO in bf16 on CPUs with AMX or AVX-512 BF16 (`OPENVINO_BIG_BATCH`; in fp32 on others,
`openvino_bf16`), which passes the accuracy gate of issue 9 and costs about 1.5-2x less CPU per pair than ONNX
Runtime fp32 there (fp32 OpenVINO: about 1.4x less, measured on an AVX2-only AMD EPYC); ``onnx`` is ONNX Runtime fp32 at every
batch size (int8 per path where it holds, see `PRECISIONS`), ``openvino`` OpenVINO bf16 at every batch size.
OpenVINO compiles one static-shape model per batch size used (its dynamic-shape path cost 20 ms per call at
batch 1), lazily, one infer request per thread.

Exports are cached (``$CONFORMAL_ACC_CACHE`` or ``~/.cache/conformal-acc``) under a key made of the weights'
model-card digest, the precision and the exporter versions, written atomically with a sha256 sidecar that is
checked at load (a corrupt cache entry is exported again, never trusted). `serve_saved` starts a weights
folder's served model from its export manifest (`perception.ensemble.manifest`) without importing torch when
nothing changed since a start that did; torch is imported only inside the functions that export or run eagerly.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import tempfile
import threading
import warnings
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from perception.ensemble.io import sha256_file
from perception.ensemble.manifest import export_is_valid
from perception.ensemble.spec import EnsembleSpec, mixture

if TYPE_CHECKING:
    import torch

    from perception.ensemble.models import DeepEnsemble

BACKENDS = ("auto", "onnx", "openvino", "torch")
"""Inference backends: ``auto`` (the default: ONNX Runtime fp32 below `BIG_BATCH` pairs, OpenVINO bf16 from
there on), ``onnx`` (ONNX Runtime at every batch size), ``openvino`` (OpenVINO bf16 at every batch size) and
``torch`` (eager, the reference)."""
ENGINES = ("onnx", "openvino")
"""Runtimes a served model runs on (`ServeSettings.engine`, `ServeSettings.big_batch_engine`)."""
OPENVINO_PRECISIONS = ("fp32", "bf16")
"""Precisions of the OpenVINO engine (its CPU plugin's inference-precision hint: bf16 runs the convolutions
and matrix products on AMX / AVX-512 BF16 with fp32 accumulation; the outputs are fp32)."""
OPENVINO_BIG_BATCH = ("openvino", "bf16")
"""The default (``auto``) engine and precision of big batches. Gate (`benchmarks/perception.py
--precision-gate 1500`, 1,500 + 1,500 fresh scenes, 2026-12-16): MAE per bin within +0.002 m of fp32 (every
path within +0.008 m), coverage recalibrated on the bf16 model within 1.13 pp (paper model, at 0.8; all-conditions
model 0.53 pp, per Mondrian group 1.30 pp), OOD alarms agreeing on >= 99.9 % of frames and lead-presence
decisions on 100 %: it passes for both shipped models (docs/ood.md), for 2.0-2.2x less CPU than ONNX Runtime fp32
at batch 50 (one thread)."""
PRECISIONS = ("fp32", "int8", "bf16")
EXPORT_PRECISIONS = ("fp32", "int8")
"""Precisions of the ONNX exports themselves (`cached_export`)."""
"""Served precisions. ``fp32`` is the default. ``int8`` is per-path mixed precision, selectable and NOT the
default (the paper model's outputs stay the fp32 ones): static QDQ (onnxruntime.quantization, per-channel int8
weights, uint8 activations with percentile ranges on rendered calibration frames the caller passes in) of each
path's backbone, kept only for the paths whose int8 headway agrees with fp32 (`quantize_int8`). On the paper
model only the MobileNetV2 path holds (MAE 0.148 / 0.264 / 0.469 -> 0.153 / 0.269 / 0.464 m over 2-20 / 20-40 /
40-60 m, ensemble within +0.002 m; gate passes), for about 1.1x less CPU time at batch 50: the MobileNetV3 path
(0.18 -> 0.49 m at 2-20 m with percentile ranges, 2.8 m with MinMax) and the EfficientNet path (collapses to a
near-constant 30 m output, with MinMax, percentile, entropy ranges, with the squeeze-excitation branches and the
first conv kept in float and with only its Convs quantised) do not. The previous whole-graph attempt failed
for two more reasons, fixed here: the stacked-output tail was quantised (one uint8 range over all paths'
variances sent the small ones to 0), and ONNX pre-processing leaves the nodes it adds unnamed, so node
exclusions missed them. bf16 has no onnxruntime CPU kernels for these ops: it is served by OpenVINO
(`ServeSettings.engine` / `big_batch_engine` = ``openvino``; int8 is ONNX Runtime only)."""
INT8_PATH_TOLERANCE_M = 0.05
"""A path stays int8 when its int8 headway is within this (m, mean per fp32 bin) of its fp32 headway on the
held-out calibration frames: the issue's MAE margin (+0.05 m per bin), checked without labels."""
INT8_PERCENTILE = 99.99
"""Activation ranges: this percentile of the calibration histogram (MinMax let rare outliers set the range)."""
INT8_META = "conformal_acc.int8"
"""Model metadata key of `quantize_int8`'s report (which paths are int8, their agreement)."""
INT8_VERSION = 3
"""Part of the int8 cache key: a change of the quantisation recipe makes new exports."""
QUANT_CALIBRATION_PAIRS = 512
"""Calibration frames read by the int8 quantiser (the first ones of what the caller passes)."""
OPSET = 17
CACHE_ENV = "CONFORMAL_ACC_CACHE"
BIG_BATCH = 8
"""From this batch size on, the served model splits the batch into `ServeSettings.chunk_pairs` chunks run
concurrently on `ServeSettings.big_batch_threads` worker threads (one intra-op thread each)."""


@dataclass(frozen=True)
class Job:
    """A queued call: its Future on a worker (None: no workers, it runs at `ServedEnsemble.gather`)."""

    future: Future[Any] | None
    fn: Any
    args: tuple[Any, ...]


@dataclass(frozen=True)
class ServeSettings:
    """How the ensemble is served."""

    precision: str = "fp32"
    """One of `PRECISIONS`: ``int8`` needs the ``onnx`` engine, ``bf16`` the ``openvino`` one."""
    engine: str = "onnx"
    """Runtime of batches below `BIG_BATCH` pairs, one of `ENGINES`."""
    big_batch_engine: str | None = None
    """Runtime from `BIG_BATCH` pairs on (None: `engine`)."""
    big_batch_precision: str | None = None
    """Precision from `BIG_BATCH` pairs on (None: `precision`)."""
    threads: int = 1
    """Intra-op threads for small batches (one ego): more threads only add synchronisation at batch 1."""
    big_batch_threads: int = 2
    """Worker threads from `BIG_BATCH` pairs on (dozens of egos in one step); 1 = always one thread. Each worker
    runs whole chunks on a one-intra-op-thread session (ONNX Runtime releases the GIL): on this model that
    beat two intra-op threads on one call, and it lets the loop overlap inference with rendering
    (`ServedEnsemble.submit`)."""
    chunk_pairs: int | None = None
    """Stereo pairs per chunk when a big batch is split over the workers (None: the big-batch engine's
    `CHUNK_PAIRS`). ONNX Runtime: one thread's cost per pair is flat from 5 to 10 pairs (1.4-1.6 ms; 2 pairs:
    1.9-2.2 ms), and smaller chunks start the worker sooner while the loop renders and split the last ones more
    evenly: 50 egos ran 1.2-1.8x faster with 5 than with 10 (`benchmarks/scale.py --peer chunk
    --peer-chunk-pairs 10`, loaded machine). OpenVINO bf16 gains more from bigger batches (CPU ms per pair,
    one thread: 1.95 at 1, 1.31 at 5, 1.07 at 10, 0.95 at 25, 0.90 at 50)."""
    cache_dir: Path | None = None
    """Where exports are kept (None: ``$CONFORMAL_ACC_CACHE`` or ``~/.cache/conformal-acc``)."""

    def __post_init__(self) -> None:
        if self.precision not in PRECISIONS:
            raise ValueError(f"ServeSettings.precision must be one of {PRECISIONS} (got {self.precision!r})")
        for name in ("engine", "big_batch_engine"):
            v = getattr(self, name)
            if v is not None and v not in ENGINES:
                raise ValueError(f"ServeSettings.{name} must be one of {ENGINES} (got {v!r})")
        if self.big_batch_precision is not None and self.big_batch_precision not in PRECISIONS:
            raise ValueError(
                f"ServeSettings.big_batch_precision must be one of {PRECISIONS} (got {self.big_batch_precision!r})"
            )
        for engine, precision, what in (
            (self.engine, self.precision, "precision"),
            (self.big_engine, self.big_precision, "big_batch_precision"),
        ):
            if engine == "openvino" and precision not in OPENVINO_PRECISIONS:
                raise ValueError(
                    f"ServeSettings.{what} {precision!r} is not served by OpenVINO (valid: {OPENVINO_PRECISIONS})"
                )
            if engine == "onnx" and precision == "bf16":
                raise ValueError(
                    f"ServeSettings.{what} 'bf16' needs the 'openvino' engine (onnxruntime has no bf16 CPU kernels)"
                )
        for name in ("threads", "big_batch_threads", "chunk_pairs"):
            v = getattr(self, name)
            if v is None and name == "chunk_pairs":
                continue
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"ServeSettings.{name} must be an integer >= 1 (got {v!r})")

    @property
    def big_engine(self) -> str:
        """The engine from `BIG_BATCH` pairs on."""
        return self.big_batch_engine or self.engine

    @property
    def big_precision(self) -> str:
        """The precision from `BIG_BATCH` pairs on."""
        return self.big_batch_precision or self.precision

    @property
    def chunk(self) -> int:
        """Pairs per worker chunk: `chunk_pairs`, else the big-batch engine's `CHUNK_PAIRS`."""
        return self.chunk_pairs if self.chunk_pairs is not None else CHUNK_PAIRS[self.big_engine]


CHUNK_PAIRS = {"onnx": 5, "openvino": 10}
"""Default pairs per worker chunk of each big-batch engine (`ServeSettings.chunk_pairs`)."""


def default_cache_dir() -> Path:
    env = os.environ.get(CACHE_ENV)
    return Path(env) if env else Path.home() / ".cache" / "conformal-acc"


def cache_root(cache_dir: Path | None = None) -> Path:
    """The folder exports (and their manifests) live in, created: `cache_dir`, else `default_cache_dir`, else
    a folder in the temporary directory when that one cannot be created (a container, a CI runner without a
    writable home: the export still works, cached per machine boot). A given `cache_dir` that cannot be made
    raises OSError."""
    root = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    try:
        root.mkdir(parents=True, exist_ok=True)
    except OSError:
        if cache_dir is not None:
            raise
        root = Path(tempfile.gettempdir()) / "conformal-acc"
        root.mkdir(parents=True, exist_ok=True)
    return root


@functools.cache
def _graph_class() -> Any:
    """The exported module's class, defined at first use: torch is imported only when something is exported."""
    import torch
    from torch import nn

    class _Graph(nn.Module):
        """uint8 NHWC pair -> per-path (mu (B, m) m, var (B, m) m^2, z (B, sum embed)): what gets exported."""

        def __init__(self, ens: DeepEnsemble) -> None:
            super().__init__()
            self.ens = ens
            s = ens.spec
            self.offset = 255.0 * s.pixel_mean
            self.scale = 1.0 / (255.0 * s.pixel_std)
            self.range_m = s.range_m

        def forward(
            self, left: torch.Tensor, right: torch.Tensor
        ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
            lt = (left.permute(0, 3, 1, 2).float() - self.offset) * self.scale
            rt = (right.permute(0, 3, 1, 2).float() - self.offset) * self.scale
            mus, vars_, zs = [], [], []
            for path in self.ens.path_modules:
                z = path.embedding(lt, rt)
                mu, var = path.head(z)
                mus.append(mu)
                vars_.append(var)
                zs.append(z)
            r = self.range_m
            return torch.stack(mus, dim=1) * r, torch.stack(vars_, dim=1) * (r * r), torch.cat(zs, dim=1)

    return _Graph


def export_onnx(ens: DeepEnsemble, path: Path) -> None:
    """Export the ensemble (eval mode, folded or not) with a dynamic batch axis (opset 17, TorchScript exporter:
    the dynamo exporter of torch 2.x failed on these graphs when it was tried)."""
    import torch

    h, w = ens.spec.image_hw
    g = _graph_class()(ens).eval()
    x = torch.zeros(2, h, w, 3, dtype=torch.uint8)
    batch = {0: "batch"}
    with torch.no_grad(), warnings.catch_warnings():
        # the TorchScript exporter is deprecated in torch 2.9+, but it is the one that exports these graphs
        warnings.simplefilter("ignore", DeprecationWarning)
        torch.onnx.export(
            g,
            (x, x),
            str(path),
            input_names=["left", "right"],
            output_names=["mu", "var", "z"],
            dynamic_axes={"left": batch, "right": batch, "mu": batch, "var": batch, "z": batch},
            opset_version=OPSET,
            dynamo=False,
        )


def weights_digest(ens: DeepEnsemble) -> str:
    """Digest of the ensemble's parameters and spec (identifies an export without trusting file names)."""
    # ens is a torch module: torch is loaded already (no import here)
    h = hashlib.sha256(json.dumps(ens.spec.to_dict(), sort_keys=True).encode())
    h.update(b"folded" if ens.folded else b"unfolded")
    for k, v in ens.state_dict().items():
        h.update(k.encode())
        h.update(v.detach().cpu().contiguous().numpy().tobytes())
    return h.hexdigest()


def frames_digest(left: NDArray[np.uint8], right: NDArray[np.uint8], headway_m: Any = None) -> str:
    """Digest of a batch of calibration frames and their labels when given (part of the int8 cache key)."""
    h = hashlib.sha256(str((left.shape, right.shape)).encode())
    h.update(np.ascontiguousarray(left).tobytes())
    h.update(np.ascontiguousarray(right).tobytes())
    if headway_m is not None:
        h.update(np.ascontiguousarray(headway_m, dtype=np.float64).tobytes())
    return h.hexdigest()


CalibrationFrames = tuple[Any, ...]
"""(left, right) uint8 (B, H, W, 3) rendered frames, optionally with their true headways (B,) in metres."""


def cache_key(ens: DeepEnsemble, precision: str, calibration_digest: str = "") -> str:
    import onnx
    import torch

    meta = f"{weights_digest(ens)}|{precision}|opset{OPSET}|torch{torch.__version__}|onnx{onnx.__version__}"
    if precision != "fp32":
        import onnxruntime

        meta += (
            f"|ort{onnxruntime.__version__}|cal{calibration_digest}|int8v{INT8_VERSION}"
            f"|tol{INT8_PATH_TOLERANCE_M}|pct{INT8_PERCENTILE}|rr{int(int8_reduce_range())}"
        )
    return hashlib.sha256(meta.encode()).hexdigest()[:24]


def _name_nodes(model: Any) -> None:
    """Give every node a unique name: ONNX's pre-processing leaves the nodes it adds (HardSwish decomposed into
    HardSigmoid and Mul) unnamed, and the quantiser selects nodes by name."""
    seen: set[str] = set()
    for i, n in enumerate(model.graph.node):
        if not n.name or n.name in seen:
            n.name = f"/unnamed_{n.op_type}_{i}"
        seen.add(n.name)


def path_backbones(model: Any) -> list[set[str]]:
    """Names of each path's backbone nodes (in path order), from the graph's topology: the ancestors of the
    path's input to the ``mu`` output's Concat, less what paths share (the input normalisation) and less the
    path's head (its Gemm / MatMul and everything after them). Raises ValueError for a graph not of this shape."""
    nodes = list(model.graph.node)
    prod = {o: n for n in nodes for o in n.output}
    n = prod.get("mu")
    while n is not None and n.op_type != "Concat":  # mu = Concat(per-path mu) * range_m
        n = next((prod[i] for i in n.input if i in prod and prod[i].op_type != "Constant"), None)
    if n is None:
        raise ValueError("not a served-ensemble graph: no Concat of per-path means feeds the 'mu' output")

    def ancestors(tensor: str) -> set[str]:
        seen: set[str] = set()
        stack = [prod[tensor]] if tensor in prod else []
        while stack:
            m = stack.pop()
            if m.name not in seen:
                seen.add(m.name)
                stack += [prod[i] for i in m.input if i in prod]
        return seen

    per_path = [ancestors(t) for t in n.input]
    counts: dict[str, int] = {}
    for a in per_path:
        for name in a:
            counts[name] = counts.get(name, 0) + 1
    by_name = {m.name: m for m in nodes}
    out = []
    for a in per_path:
        own = {name for name in a if counts[name] == 1}
        heads = [by_name[name] for name in own if by_name[name].op_type in ("Gemm", "MatMul")]
        # the head: the Gemm / MatMul nodes and their descendants within the path
        head: set[str] = set()
        for h in heads:
            head |= {x for x in own if x == h.name or h.name in ancestors(by_name[x].output[0])}
        out.append({x for x in own - head if by_name[x].op_type != "Constant"})
    return out


def _per_bin(mu: NDArray[np.float64], d: NDArray[np.float64]) -> dict[str, float]:
    """MAE (m) of `mu` against `d` in each of the issue's headway bins of `d` that holds a sample
    (`perception.evaluation.mae_by_bin` over `TARGET_BINS_M`), keyed "lo-hi"."""
    from perception.evaluation import TARGET_BINS_M, mae_by_bin

    return {f"{b.lo_m:g}-{b.hi_m:g}": b.mae_m for b in mae_by_bin(mu, d, TARGET_BINS_M) if b.n}


def _bin_agreement(mu_q: NDArray[np.float64], mu_f: NDArray[np.float64]) -> dict[str, float]:
    """Mean |int8 - fp32| headway (m) in each bin of the fp32 headway (labels are not needed: the int8 MAE in
    a bin exceeds the fp32 MAE by at most this much, by the triangle inequality, up to the bin edges)."""
    return _per_bin(mu_q, mu_f)


def _float_paths_read_float(model: Any, quantised: set[str]) -> None:
    """Rewire every node outside `quantised` that reads a Q/DQ copy of a float tensor made outside
    `quantised` (the shared, normalised input) to the float tensor itself, and drop the Q/DQ pairs left
    unused: the quantiser gives each consumer of the input its own pair (DedicatedQDQPair), float paths too."""
    nodes = list(model.graph.node)
    prod = {o: n for n in nodes for o in n.output}
    source: dict[str, str] = {}
    for n in nodes:
        if n.op_type == "DequantizeLinear" and n.input[0] in prod:
            q = prod[n.input[0]]
            src = prod.get(q.input[0])
            if q.op_type == "QuantizeLinear" and src is not None and src.name not in quantised:
                source[n.output[0]] = q.input[0]
    for n in nodes:
        if n.name not in quantised and n.op_type not in ("QuantizeLinear", "DequantizeLinear"):
            for i, t in enumerate(n.input):
                if t in source:
                    n.input[i] = source[t]
    used = {t for n in model.graph.node for t in n.input} | {o.name for o in model.graph.output}
    changed = True
    while changed:  # drop Q/DQ nodes nothing reads any more
        changed = False
        for n in list(model.graph.node):
            if n.op_type in ("QuantizeLinear", "DequantizeLinear") and not any(o in used for o in n.output):
                model.graph.node.remove(n)
                changed = True
        used = {t for n in model.graph.node for t in n.input} | {o.name for o in model.graph.output}


def _mae_increase(
    mu_q: NDArray[np.float64], mu_f: NDArray[np.float64], d: NDArray[np.float64]
) -> dict[str, float]:
    """int8 MAE - fp32 MAE (m) in each bin of the true headway `d`."""
    fp32 = _per_bin(mu_f, d)
    return {k: v - fp32[k] for k, v in _per_bin(mu_q, d).items()}


def quantize_int8(
    fp32_path: Path,
    out: Path,
    left: NDArray[np.uint8],
    right: NDArray[np.uint8],
    batch: int = 32,
    tolerance_m: float | None = None,
    headway_m: NDArray[np.float64] | None = None,
) -> dict[str, Any]:
    """Static QDQ int8 model of an fp32 export, per path: per-channel int8 weights, uint8 activations with
    percentile (99.99) ranges read on the first frames of `left` / `right` (uint8 (B, H, W, 3) rendered
    frames), each path's backbone quantised on its own (its head, the shared input normalisation and the
    output stacking stay float; the input gets one Q/DQ pair per quantised path). A path stays int8 only when,
    on the frames not used for the ranges, its int8 MAE exceeds its fp32 MAE by at most `tolerance_m` (default
    `INT8_PATH_TOLERANCE_M`) in every bin of the true headway `headway_m` (without labels: its mean |int8 -
    fp32| headway in every bin of the fp32 headway, a stricter bound); the others are served in fp32.
    Returns the report written into the model's metadata (``conformal_acc.int8``): the int8 path indices and
    each path's agreement per bin."""
    import onnx
    from onnxruntime.quantization import (
        CalibrationDataReader,
        CalibrationMethod,
        QuantFormat,
        QuantType,
        quantize_static,
    )
    from onnxruntime.quantization.shape_inference import quant_pre_process

    tol = INT8_PATH_TOLERANCE_M if tolerance_m is None else float(tolerance_m)
    if len(left) == 0 or len(left) != len(right):
        raise ValueError(
            f"int8 calibration needs equal, non-empty frame batches (got {len(left)}, {len(right)})"
        )
    # ranges from the first frames, the agreement check on the rest (all frames when there are too few)
    n_fit = min(QUANT_CALIBRATION_PAIRS, max(1, len(left) // 2)) if len(left) >= 4 else len(left)
    held = slice(n_fit, None) if n_fit < len(left) else slice(None)

    class _Reader(CalibrationDataReader):  # type: ignore[misc]
        def __init__(self) -> None:
            self._it = iter(
                [{"left": left[s : s + batch], "right": right[s : s + batch]} for s in range(0, n_fit, batch)]
            )

        def get_next(self) -> dict[str, NDArray[np.uint8]] | None:
            return next(self._it, None)

    pre = out.with_name(out.stem + "_pre.onnx")
    quant_pre_process(str(fp32_path), str(pre), skip_symbolic_shape=True)
    model = onnx.load(str(pre))
    _name_nodes(model)
    onnx.save(model, str(pre))
    backbones = path_backbones(model)

    def build(paths: list[int], dest: Path) -> None:
        chosen = set().union(*(backbones[k] for k in paths))
        quantize_static(
            str(pre),
            str(dest),
            _Reader(),
            quant_format=QuantFormat.QDQ,
            per_channel=True,
            activation_type=QuantType.QUInt8,
            weight_type=QuantType.QInt8,
            reduce_range=int8_reduce_range(),
            calibrate_method=CalibrationMethod.Percentile,
            nodes_to_quantize=sorted(chosen),
            # a path's own Q/DQ pair on the shared input (then the float paths are rewired to the float input)
            extra_options={"CalibPercentile": INT8_PERCENTILE, "DedicatedQDQPair": True},
        )
        q = onnx.load(str(dest))
        _float_paths_read_float(q, chosen)
        onnx.save(q, str(dest))

    def mus(path: Path) -> NDArray[np.float64]:
        sess = _session(path, 1)
        lh, rh = np.ascontiguousarray(left[held]), np.ascontiguousarray(right[held])
        outs = [
            sess.run(["mu"], {"left": lh[s : s + 64], "right": rh[s : s + 64]})[0]
            for s in range(0, len(lh), 64)
        ]
        return np.concatenate(outs).astype(np.float64)

    # the paths' quantisations do not interact (own Q/DQ pairs, float heads): one all-paths model says how
    # each path fares in int8, and a second build keeps only the paths that hold
    everything = list(range(len(backbones)))
    build(everything, out)
    mu_f, mu_q = mus(fp32_path), mus(out)
    if headway_m is None:
        agreement = [_bin_agreement(mu_q[:, k], mu_f[:, k]) for k in everything]
    else:
        d = np.asarray(headway_m, dtype=np.float64)[held]
        if d.shape != (len(mu_f),):
            raise ValueError(f"headway_m must have one label per frame (got shape {np.shape(headway_m)})")
        agreement = [_mae_increase(mu_q[:, k], mu_f[:, k], d) for k in everything]
    keep = [k for k in everything if agreement[k] and max(agreement[k].values()) <= tol]
    if keep != everything:
        out.unlink()
        if keep:
            build(keep, out)
        else:  # no path holds: the served model is the fp32 graph
            onnx.save(onnx.load(str(fp32_path)), str(out))
    pre.unlink(missing_ok=True)
    report = {
        "int8_paths": keep,
        "tolerance_m": tol,
        "criterion": "agreement with fp32" if headway_m is None else "MAE increase",
        "agreement_m": agreement,
        "n_ranges": n_fit,
        "n_checked": len(mu_f),
    }
    q = onnx.load(str(out))
    onnx.helper.set_model_props(q, {INT8_META: json.dumps(report)})
    onnx.save(q, str(out))
    return report


def cached_export(
    ens: DeepEnsemble,
    precision: str = "fp32",
    cache_dir: Path | None = None,
    calibration_frames: CalibrationFrames | None = None,
) -> Path:
    """Path of the ONNX export of `ens` at `precision`, exported on first use (atomic write, sha256 sidecar).
    ``int8`` needs `calibration_frames` (left, right[, headway_m]): rendered in-distribution frames for the
    activation ranges and the per-path check (with labels, the check is on MAE per bin)
    (their digest is part of the cache key, so new frames or new weights give a new model)."""
    if precision not in EXPORT_PRECISIONS:
        raise ValueError(
            f"precision must be one of {EXPORT_PRECISIONS} for an ONNX export (got {precision!r}; bf16 is "
            "OpenVINO's lowering of the fp32 export)"
        )
    if precision != "fp32" and calibration_frames is None:
        raise ValueError(
            f"precision {precision!r} needs calibration_frames (rendered in-distribution frames)"
        )
    root = cache_root(cache_dir)
    if calibration_frames is not None and len(calibration_frames) not in (2, 3):
        raise ValueError(
            f"calibration_frames must be (left, right) or (left, right, headway_m) (got {len(calibration_frames)})"
        )
    cal_digest = "" if calibration_frames is None else frames_digest(*calibration_frames)
    key = cache_key(ens, precision, cal_digest)
    target = root / f"ensemble_{precision}_{key}.onnx"
    sidecar = target.with_suffix(".sha256")
    if export_is_valid(target):
        return target
    fp32 = cached_export(ens, "fp32", cache_dir) if precision != "fp32" else None
    with tempfile.TemporaryDirectory(dir=root) as tmp:
        out = Path(tmp) / f"{precision}.onnx"
        if fp32 is not None and calibration_frames is not None:
            labels = calibration_frames[2] if len(calibration_frames) == 3 else None
            quantize_int8(fp32, out, calibration_frames[0], calibration_frames[1], headway_m=labels)
        else:
            export_onnx(ens, out)
        digest = sha256_file(out)
        os.replace(out, target)
    tmp_side = sidecar.with_suffix(f".tmp{os.getpid()}")
    tmp_side.write_text(digest + "\n")
    os.replace(tmp_side, sidecar)
    return target


def _session(path: Path, threads: int) -> Any:
    import onnxruntime as ort

    so = ort.SessionOptions()
    so.intra_op_num_threads = threads
    so.inter_op_num_threads = 1
    so.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    # no spin-waiting: on a shared, loaded machine spinning worker threads starve everything else (the same
    # effect made two torch threads 10-20x slower in the loop)
    so.add_session_config_entry("session.intra_op.allow_spinning", "0")
    so.log_severity_level = 3
    return ort.InferenceSession(str(path), sess_options=so, providers=["CPUExecutionProvider"])


_OV_PYTHON_LOCK = threading.Lock()
"""Held around every call into OpenVINO's Python API from `OpenVinoEngine.run` (see there)."""


class OpenVinoEngine:
    """An ONNX export run by OpenVINO's CPU plugin, with ONNX Runtime's ``run(None, feeds)`` call: one
    static-shape compiled model per batch size (compiled at first use of that size, kept: the dynamic-shape
    path cost about 20 ms per call at batch 1) and one infer request per thread and size (a request is not
    shared between threads; `infer` releases the GIL for all its work, as ONNX Runtime's `run` does).
    `streams` calls run concurrently, each on `threads` threads: a compiled model with one stream runs one call
    at a time, so two worker threads on a one-stream model took as long as one (measured: 47 ms for two
    concurrent 25-pair calls on one stream, 29 ms on two)."""

    def __init__(
        self, onnx_path: Path, precision: str, threads: int, cache_dir: Path | None = None, streams: int = 1
    ) -> None:
        import openvino as ov

        if precision not in OPENVINO_PRECISIONS:
            raise ValueError(f"OpenVINO precision must be one of {OPENVINO_PRECISIONS} (got {precision!r})")
        self.precision = precision
        self.threads = threads
        self.streams = streams
        self._core = ov.Core()
        self._tensor = ov.Tensor
        if cache_dir is not None:
            # compiled blobs cached on disk: a new process compiles a size in ~0.1 s instead of ~1 s
            self._core.set_property({"CACHE_DIR": str(Path(cache_dir) / "openvino")})
        self._model = self._core.read_model(str(onnx_path))
        self._config = {
            "INFERENCE_PRECISION_HINT": "f32" if precision == "fp32" else "bf16",
            "INFERENCE_NUM_THREADS": threads * streams,
            "NUM_STREAMS": streams,
            # a shared machine: pinning threads to cores would fight the renderer and other processes
            "ENABLE_CPU_PINNING": False,
        }
        self._compiled: dict[int, Any] = {}
        self._lock = threading.Lock()
        self._local = threading.local()

    @property
    def batch_sizes(self) -> list[int]:
        """The batch sizes compiled so far."""
        return sorted(self._compiled)

    def _request(self, batch: int) -> Any:
        reqs: dict[int, Any] | None = getattr(self._local, "requests", None)
        if reqs is None:
            reqs = self._local.requests = {}
        req = reqs.get(batch)
        if req is None:
            with self._lock:
                compiled = self._compiled.get(batch)
                if compiled is None:
                    model = self._model.clone()
                    shapes = {
                        i.get_any_name(): [batch, *list(i.get_partial_shape())[1:]] for i in model.inputs
                    }
                    model.reshape(shapes)
                    compiled = self._compiled[batch] = self._core.compile_model(model, "CPU", self._config)
            req = reqs[batch] = compiled.create_infer_request()
        return req

    def run(self, output_names: Any, feeds: dict[str, NDArray[np.uint8]]) -> list[NDArray[np.float32]]:
        """(mu, var, z) of the batch in `feeds` (``output_names`` is ignored: always the three outputs).

        OpenVINO's Python side (input dispatch, tensor and element-type calls) is entered by one thread at a time
        (`_OV_PYTHON_LOCK`): two worker threads in `InferRequest.infer`'s input dispatch at once deadlocked, both
        inside `Type.to_dtype` (seen twice in the test suite, never under a lock). The inference itself runs
        outside the lock (`start_async` / `wait`, the GIL released), so the workers still infer in parallel."""
        batch = len(feeds["left"])
        tensor = self._tensor
        with _OV_PYTHON_LOCK:  # also around `_request`: compiling and creating a request are Python API calls
            req = self._request(batch)
            for name, arr in feeds.items():
                req.set_tensor(name, tensor(arr, shared_memory=True))
            req.start_async()
        req.wait()
        with _OV_PYTHON_LOCK:
            # copies: the request's output buffers are reused by its next call
            return [np.array(req.get_tensor(name).data, copy=True) for name in ("mu", "var", "z")]


@functools.cache
def cpu_flags() -> frozenset[str]:
    """The CPU's feature flags (Linux /proc/cpuinfo; empty where it cannot be read)."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("flags"):
                return frozenset(line.split(":", 1)[1].split())
    except OSError:  # pragma: no cover - not Linux
        pass
    return frozenset()


VNNI_FLAGS = frozenset({"avx512_vnni", "avx_vnni", "amx_int8"})


def int8_reduce_range() -> bool:
    """Whether int8 weights are quantised to 7 bits (`quantize_static(reduce_range=True)`): on x86 CPUs without
    VNNI, ONNX Runtime's uint8 x int8 convolutions add pairs of products in saturating 16-bit lanes
    (onnxruntime's quantisation docs advise reduce_range there). Measured on an AMD EPYC with AVX2 only: 8-bit
    weights moved the MobileNetV2 path's headway by 0.31 m (2-20 m) from fp32, 7-bit ones kept it within
    `INT8_PATH_TOLERANCE_M`. With VNNI (or where the flags cannot be read) the weights keep 8 bits."""
    flags = cpu_flags()
    return bool(flags) and not (flags & VNNI_FLAGS)


@functools.cache
def openvino_bf16() -> bool:
    """Whether OpenVINO's CPU plugin runs bf16 natively here (AMX or AVX-512 BF16: ``BF16`` among its
    optimisation capabilities). Elsewhere (e.g. AVX2-only CPUs) it ignores a bf16 hint and runs fp32, so the
    backends that would use bf16 use fp32 and say so (`backend_settings`, `ServedEnsemble.backend`)."""
    if not openvino_available():
        return False
    import openvino as ov

    try:
        return "BF16" in ov.Core().get_property("CPU", "OPTIMIZATION_CAPABILITIES")
    except Exception:  # noqa: BLE001 - a plugin that cannot say: assume no bf16 (fp32 is always right)
        return False


def openvino_available() -> bool:
    """Whether the openvino package imports (it is a dependency; a broken install falls back to ONNX Runtime)."""
    try:
        import openvino  # noqa: F401
    except ImportError:
        return False
    return True


def _engine(
    path: Path, engine: str, precision: str, threads: int, cache_dir: Path | None, streams: int = 1
) -> Any:
    """An ONNX Runtime session (`threads` intra-op threads; thread-safe, any number of concurrent calls) or an
    `OpenVinoEngine` (`streams` concurrent calls of `threads` threads each)."""
    if engine == "openvino":
        cache = cache_dir if cache_dir is not None else path.parent
        return OpenVinoEngine(path, precision, threads, cache, streams=streams)
    return _session(path, threads)


class ServedEnsemble:
    """A DeepEnsemble served by ONNX Runtime and / or OpenVINO (`ServeSettings.engine`, `big_batch_engine`);
    implements perception.estimator.HeadwayEstimator.

    >>> from perception.ensemble import load_ensemble                     # doctest: +SKIP
    >>> served = ServedEnsemble.from_ensemble(load_ensemble())            # doctest: +SKIP
    >>> mu, var = served.estimate(left_u8, right_u8)                      # doctest: +SKIP
    """

    def __init__(
        self,
        onnx_path: Path,
        spec: EnsembleSpec,
        calibration_scores: NDArray[np.float64],
        settings: ServeSettings | None = None,
        big_batch_path: Path | None = None,
    ) -> None:
        """`onnx_path`: the export served below `BIG_BATCH` pairs; `big_batch_path`: the one served from there
        on (None: the same file)."""
        self.settings = st = native_precision(settings or ServeSettings())
        self.onnx_path = Path(onnx_path)
        self.big_batch_path = Path(big_batch_path) if big_batch_path is not None else self.onnx_path
        self.spec = spec
        self.calibration_scores: NDArray[np.float64] = np.sort(np.asarray(calibration_scores, np.float64))
        cache = st.cache_dir
        self._small = _engine(self.onnx_path, st.engine, st.precision, st.threads, cache)
        # the big-batch engine: one-thread calls run concurrently by the workers. ONNX Runtime: InferenceSession.run
        # is thread-safe, so `_small` is reused when it is the same one-thread session; OpenVINO: a model of its
        # own with one stream per worker thread (and a request per thread)
        self._big_par: Any = None
        """OpenVINO: the big-batch model with one stream per worker thread, for a whole batch split over the
        workers (`run`); the loop's streamed chunks (`run_chunk`) use the one-stream `_big_one`: in the loop the
        worker infers while the main thread renders, and a second stream cost the renderer more (its idle
        threads: 50 egos 0.94-0.99x the real-time factor of ONNX Runtime with two streams, 1.05-1.15x with one,
        loaded machine, same runs)."""
        if st.big_engine == "openvino":
            self._big_one = _engine(self.big_batch_path, "openvino", st.big_precision, 1, cache)
            if st.big_batch_threads > 1:
                self._big_par = _engine(
                    self.big_batch_path, "openvino", st.big_precision, 1, cache, streams=st.big_batch_threads
                )
        elif (st.engine, st.precision, st.threads, self.onnx_path) == (
            "onnx",
            st.big_precision,
            1,
            self.big_batch_path,
        ):
            self._big_one = self._small
        else:
            self._big_one = _engine(self.big_batch_path, "onnx", st.big_precision, 1, cache)
        self._pool: ThreadPoolExecutor | None = None
        self.int8_report: dict[str, Any] | None = None
        """`quantize_int8`'s report for an int8 model (which paths are served in int8), else None."""
        if st.engine == "onnx":
            meta = self._small.get_modelmeta().custom_metadata_map
            self.int8_report = json.loads(meta[INT8_META]) if INT8_META in meta else None
        self.last_embedding: NDArray[np.float32] | None = None
        """Path embeddings z (B, sum embed_dim) of the last call (`perception.ood` reads them)."""

    @classmethod
    def from_ensemble(
        cls,
        ens: DeepEnsemble,
        settings: ServeSettings | None = None,
        calibration_frames: CalibrationFrames | None = None,
    ) -> ServedEnsemble:
        """Export (or reuse the cached export of) `ens` and serve it, with the ensemble's calibration scores.
        A quantised precision needs `calibration_frames`; its scores are the fp32 model's until `recalibrate`
        computes the served model's own (the conformal guarantee is for the model that is served)."""
        settings = settings or ServeSettings()

        def export(engine: str, precision: str) -> Path:
            p = export_precision(engine, precision)
            return cached_export(ens, p, settings.cache_dir, calibration_frames if p != "fp32" else None)

        path = export(settings.engine, settings.precision)
        big = export(settings.big_engine, settings.big_precision)
        return cls(path, ens.spec, ens.calibration_scores, settings, big)

    @property
    def backend(self) -> str:
        """What serves the model, e.g. ``onnx fp32`` or ``onnx fp32 < 8 pairs <= openvino bf16``."""
        st = self.settings
        small = f"{st.engine} {st.precision}"
        big = f"{st.big_engine} {st.big_precision}"
        return small if small == big else f"{small} < {BIG_BATCH} pairs <= {big}"

    def warm(self, batch_sizes: list[int]) -> None:
        """Compile the big-batch engine's static shapes for these batch sizes now (OpenVINO compiles a size at
        its first call, ~0.1-1 s: a loop warms its chunk sizes before its first step); no-op for ONNX Runtime."""
        if isinstance(self._big_one, OpenVinoEngine):
            for b in sorted(set(batch_sizes)):
                self._big_one._request(b)

    @property
    def chunk_pairs(self) -> int:
        """Pairs per worker chunk of a big batch (`ServeSettings.chunk`)."""
        return self.settings.chunk

    def recalibrate(
        self, left_u8: NDArray[np.uint8], right_u8: NDArray[np.uint8], headway_m: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        """Replace the calibration scores by the served model's own on a calibration split (headways clipped
        to the model's range, as training does); returns them sorted."""
        d = np.minimum(np.asarray(headway_m, dtype=np.float64), self.range_m)
        self.set_calibration_scores(self.scores(left_u8, right_u8, d))
        return self.calibration_scores

    @property
    def range_m(self) -> float:
        return self.spec.range_m

    @property
    def camera(self) -> dict[str, Any]:
        return dict(self.spec.camera)

    @property
    def path_names(self) -> list[str]:
        return [p.name for p in self.spec.paths]

    def set_calibration_scores(self, scores: NDArray[np.float64]) -> None:
        scores = np.asarray(scores, dtype=np.float64)
        if scores.ndim != 1 or not np.all(np.isfinite(scores)):
            raise ValueError(f"calibration scores must be a finite 1-D array (got shape {scores.shape})")
        self.calibration_scores = np.sort(scores)

    def _check(self, name: str, a: NDArray[np.uint8]) -> NDArray[np.uint8]:
        h, w = self.spec.image_hw
        a = np.asarray(a)
        if a.dtype != np.uint8 or a.ndim != 4 or a.shape[1:] != (h, w, 3):
            raise ValueError(
                f"{name} batch must be uint8 of shape (B, {h}, {w}, 3) (got {a.dtype} {a.shape})"
            )
        return np.ascontiguousarray(a)

    @property
    def pool(self) -> ThreadPoolExecutor | None:
        """The worker threads of big batches: `ServeSettings.big_batch_threads` - 1 of them, because the
        calling thread is the last worker (`gather`); None with one thread."""
        if self._pool is None and self.settings.big_batch_threads > 1:
            self._pool = ThreadPoolExecutor(self.settings.big_batch_threads - 1, thread_name_prefix="served")
        return self._pool

    def close(self) -> None:
        """Stop the worker threads (a later big batch starts them again)."""
        if self._pool is not None:
            self._pool.shutdown(wait=True)
            self._pool = None

    def submit(self, fn: Any, *args: Any) -> Job:
        """Queue ``fn(*args)`` for a worker thread (no workers: it runs at `gather`). The loop submits each
        rendered chunk of egos with `run_chunk` while it renders the next one."""
        pool = self.pool
        return Job(pool.submit(fn, *args) if pool is not None else None, fn, args)

    @staticmethod
    def gather(jobs: list[Job]) -> list[Any]:
        """The jobs' results in order. The calling thread runs every job that no worker has started yet, from
        the last one back (the workers take them from the front), so exactly `big_batch_threads` threads work
        and none waits while work is queued; a job's exception is raised here."""
        out: list[Any] = [None] * len(jobs)
        for i in range(len(jobs) - 1, -1, -1):
            j = jobs[i]
            if j.future is None or j.future.cancel():
                out[i] = j.fn(*j.args)
        for i, j in enumerate(jobs):
            if j.future is not None and not j.future.cancelled():
                out[i] = j.future.result()
        return out

    def run_chunk(
        self, left_u8: NDArray[np.uint8], right_u8: NDArray[np.uint8]
    ) -> tuple[NDArray[np.float32], NDArray[np.float32], NDArray[np.float32]]:
        """One call on the big-batch engine's one-thread session, in the calling thread: raw float32 (mu, var,
        z) of a chunk of a big batch (`BIG_BATCH` pairs or more in the step)."""
        left, right = self._check("left", left_u8), self._check("right", right_u8)
        if len(left) != len(right):
            raise ValueError(f"left and right batch sizes differ ({len(left)} vs {len(right)})")
        mu, var, z = self._big_one.run(None, {"left": left, "right": right})
        return mu, var, z

    def _run_par(self, left: NDArray[np.uint8], right: NDArray[np.uint8]) -> list[NDArray[np.float32]]:
        """`run_chunk` on the one-stream-per-worker OpenVINO model (a share of a whole batch in `run`)."""
        out: list[NDArray[np.float32]] = self._big_par.run(None, {"left": left, "right": right})
        return out

    def run_small(
        self, left_u8: NDArray[np.uint8], right_u8: NDArray[np.uint8]
    ) -> tuple[NDArray[np.float32], NDArray[np.float32], NDArray[np.float32]]:
        """One call on the small-batch session (`ServeSettings.threads`), in the calling thread: raw float32
        (mu, var, z) of a batch below `BIG_BATCH` pairs."""
        left, right = self._check("left", left_u8), self._check("right", right_u8)
        if len(left) != len(right):
            raise ValueError(f"left and right batch sizes differ ({len(left)} vs {len(right)})")
        mu, var, z = self._small.run(None, {"left": left, "right": right})
        return mu, var, z

    def run(
        self, left_u8: NDArray[np.uint8], right_u8: NDArray[np.uint8], batch_size: int = 256
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float32]]:
        """Per-path (mu (B, m), var (B, m)) float64 in metres / m^2 and the embeddings z (B, E) float32."""
        left, right = self._check("left", left_u8), self._check("right", right_u8)
        if len(left) != len(right):
            raise ValueError(f"left and right batch sizes differ ({len(left)} vs {len(right)})")
        outs: list[Any]
        if len(left) >= BIG_BATCH and self.pool is not None:
            c = self.chunk_pairs
            fn: Any = self.run_chunk
            if self._big_par is not None:
                # a whole batch at once (not streamed): one even share per thread, up to `batch_size`, because
                # OpenVINO bf16's cost per pair falls with the batch (ONNX Runtime's is flat from 5 pairs on),
                # on the model with one stream per thread
                c = min(max(c, -(-len(left) // self.settings.big_batch_threads)), max(batch_size, c))
                fn = self._run_par
            jobs = [self.submit(fn, left[s : s + c], right[s : s + c]) for s in range(0, len(left), c)]
            outs = self.gather(jobs)
        else:
            step = max(batch_size, 1)
            engine = self._big_one if len(left) >= BIG_BATCH else self._small
            outs = [
                engine.run(None, {"left": left[s : s + step], "right": right[s : s + step]})
                for s in range(0, max(len(left), 1), step)
            ]
        return self.join(outs)

    def join(self, outs: list[Any]) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float32]]:
        """Concatenate chunk outputs (mu, var, z) as `run` returns them (and keep z in `last_embedding`)."""
        z_all = np.concatenate([o[2] for o in outs]).astype(np.float32, copy=False)
        self.last_embedding = z_all
        mu = np.concatenate([o[0] for o in outs]).astype(np.float64)
        return mu, np.concatenate([o[1] for o in outs]).astype(np.float64), z_all

    def predict_paths(
        self, left_u8: NDArray[np.uint8], right_u8: NDArray[np.uint8], batch_size: int = 256
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        mu, var, _ = self.run(left_u8, right_u8, batch_size)
        return mu, var

    def estimate(
        self, left_u8: NDArray[np.uint8], right_u8: NDArray[np.uint8]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Eq. 7 mixture (mu (B,), var (B,)) in metres and m^2."""
        mus, vars_ = self.predict_paths(left_u8, right_u8)
        return mixture(mus, vars_)

    def scores(
        self, left_u8: NDArray[np.uint8], right_u8: NDArray[np.uint8], headway_m: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        """Normalised nonconformity scores |mu - d| / sigma of the served mixture, unsorted."""
        mu, var = self.estimate(left_u8, right_u8)
        return np.abs(mu - np.asarray(headway_m, dtype=np.float64)) / np.sqrt(var)


def export_precision(engine: str, precision: str) -> str:
    """The ONNX export an engine serves a precision from: OpenVINO reads the fp32 export and lowers its
    precision itself; ONNX Runtime's int8 is an export of its own."""
    return precision if engine == "onnx" else "fp32"


def native_precision(st: ServeSettings) -> ServeSettings:
    """`st`, with fp32 wherever it asks for bf16 on a CPU without native bf16 (`openvino_bf16`), and a warning:
    OpenVINO would run fp32 there anyway, and the served model's name (`ServedEnsemble.backend`) says what
    runs."""
    import dataclasses

    if "bf16" not in (st.precision, st.big_batch_precision) or openvino_bf16():
        return st
    warnings.warn(
        "this CPU has no native bf16 (OpenVINO's CPU plugin lists no BF16 capability): bf16 is served as fp32",
        stacklevel=3,
    )
    return dataclasses.replace(
        st,
        precision="fp32" if st.precision == "bf16" else st.precision,
        big_batch_precision="fp32" if st.big_batch_precision == "bf16" else st.big_batch_precision,
    )


def backend_settings(backend: str, settings: ServeSettings | None = None) -> ServeSettings:
    """`settings` (threads, chunks, cache) with the engines and precisions of a served backend name:
    ``auto`` = ONNX Runtime fp32 below `BIG_BATCH` pairs and `OPENVINO_BIG_BATCH` from there on (ONNX Runtime
    fp32 with a warning when openvino does not import); ``onnx`` = ONNX Runtime at `settings.precision` for
    every batch; ``openvino`` = OpenVINO bf16 for every batch. On a CPU without native bf16 (`openvino_bf16`)
    OpenVINO serves fp32 instead: measured on an AMD EPYC with AVX2 only, OpenVINO fp32 in 10-pair chunks
    costs 1.6 CPU ms per pair against ONNX Runtime's 2.3, so big batches stay on OpenVINO."""
    import dataclasses

    st = settings or ServeSettings()
    if backend == "auto":
        if not openvino_available():
            warnings.warn(
                "openvino does not import: big batches are served by ONNX Runtime fp32", stacklevel=2
            )
            return dataclasses.replace(
                st, engine="onnx", precision="fp32", big_batch_engine=None, big_batch_precision=None
            )
        big_engine, big_precision = OPENVINO_BIG_BATCH
        return dataclasses.replace(
            st,
            engine="onnx",
            precision="fp32",
            big_batch_engine=big_engine,
            big_batch_precision=big_precision if openvino_bf16() else "fp32",
        )
    if backend == "onnx":
        return dataclasses.replace(st, engine="onnx", big_batch_engine=None, big_batch_precision=None)
    if backend == "openvino":
        return dataclasses.replace(
            st,
            engine="openvino",
            precision="bf16" if openvino_bf16() else "fp32",
            big_batch_engine=None,
            big_batch_precision=None,
        )
    raise ValueError(
        f"unknown served backend {backend!r} (valid: {', '.join(b for b in BACKENDS if b != 'torch')})"
    )


def serve(
    ens: DeepEnsemble, backend: str = "auto", settings: ServeSettings | None = None
) -> DeepEnsemble | ServedEnsemble:
    """The estimator for a backend name (one of `BACKENDS`); an unknown name lists the valid ones."""
    if backend == "torch":
        return ens
    if backend in BACKENDS:
        return ServedEnsemble.from_ensemble(ens, backend_settings(backend, settings))
    raise ValueError(f"unknown inference backend {backend!r} (valid: {', '.join(BACKENDS)})")


@dataclass(frozen=True)
class SavedModel:
    """What `serve_saved` started: the estimator, and the torch ensemble when this start loaded it."""

    estimator: Any
    """A `ServedEnsemble`, or the `DeepEnsemble` itself for backend ``torch``."""
    ensemble: DeepEnsemble | None
    """The loaded torch ensemble; None when the served model started from the export manifest (torch is then not
    imported: `perception.ensemble.manifest`)."""


def serve_saved(
    model_dir: str | Path | None = None,
    backend: str = "auto",
    settings: ServeSettings | None = None,
    torch_threads: int | None = None,
) -> SavedModel:
    """The estimator of the ensemble saved in `model_dir` (None: the shipped weights) for a backend name (one of
    `BACKENDS`): ``serve(load_ensemble(model_dir), backend, settings)``, except that when the export manifest of
    the folder (`perception.ensemble.manifest`) matches its files, the package versions and valid cached
    exports, the served model starts from them without importing torch or torchvision (the same exports, spec
    and calibration scores: the same outputs bit for bit). Otherwise torch loads the folder (`torch_threads`:
    torch's intra-op threads, set before loading) and the manifest is written for the next start."""
    from perception.ensemble import manifest
    from perception.ensemble.io import SHIPPED_DIR

    d = SHIPPED_DIR if model_dir is None else Path(model_dir)
    st = None
    if backend != "torch":
        st = backend_settings(backend, settings)  # also refuses an unknown backend name
        small = export_precision(st.engine, st.precision)
        big = export_precision(st.big_engine, st.big_precision)
        needed = {small, big}
        root = cache_root(st.cache_dir)
        hit = manifest.find_exports(root, d, needed, OPSET)
        if hit is not None:
            try:
                served = ServedEnsemble(
                    hit.exports[small], hit.spec, hit.calibration_scores, st, hit.exports[big]
                )
                return SavedModel(served, None)
            except Exception:  # noqa: BLE001 - an export the runtime cannot open: any doubt takes the torch path
                pass
    import torch

    from perception.ensemble.io import load_ensemble

    if torch_threads is not None:
        torch.set_num_threads(torch_threads)
    if st is None:
        ens = load_ensemble(d)
        return SavedModel(ens, ens)
    try:
        before: manifest.WeightsSnapshot | None = manifest.snapshot(d)
        sources = manifest.source_digest()  # before the load imports and runs the torch modules
    except Exception:  # noqa: BLE001 - unreadable: load_ensemble says what is wrong with the folder
        before = None
    ens = load_ensemble(d)
    served = ServedEnsemble.from_ensemble(ens, st)
    if needed <= set(manifest.RECORDED_PRECISIONS) and before is not None:
        try:
            after = manifest.snapshot(d)
        except Exception:  # noqa: BLE001 - the folder changed under this start: record nothing
            after = None
        if after == before:  # the files this start loaded, unchanged while it exported
            exports = {small: served.onnx_path.name, big: served.big_batch_path.name}
            doc = manifest.ExportManifest(
                before,
                str(d.resolve()),
                manifest.package_versions(),
                OPSET,
                ens.spec.to_dict(),
                exports,
                sources,
            )
            manifest.write_manifest(root, doc)
    return SavedModel(served, ens)


def torch_run(
    ens: DeepEnsemble, left_u8: NDArray[np.uint8], right_u8: NDArray[np.uint8], batch_size: int = 256
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float32]]:
    """Eager counterpart of `ServedEnsemble.run`: per-path (mu, var) in metres / m^2 and the embeddings z,
    from one pass of each path (the head reads the z it returns)."""
    import torch

    mus, vars_, zs = [], [], []
    r = ens.spec.range_m
    with torch.inference_mode():
        for s in range(0, len(left_u8), batch_size):
            lt, rt = ens.preprocess(left_u8[s : s + batch_size], right_u8[s : s + batch_size])
            zp = [p.embedding(lt, rt) for p in ens.path_modules]
            heads = [p.head(z) for p, z in zip(ens.path_modules, zp)]
            mus.append((torch.stack([h[0] for h in heads], dim=1) * r).double().numpy())
            vars_.append((torch.stack([h[1] for h in heads], dim=1) * (r * r)).double().numpy())
            zs.append(torch.cat(zp, dim=1).numpy())
    return np.concatenate(mus), np.concatenate(vars_), np.concatenate(zs).astype(np.float32, copy=False)
