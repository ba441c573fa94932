"""Iterative magnitude pruning of the MLP heads (section 5.1) and their compact sparse storage.

Each iteration removes ``fraction`` of the remaining weights of every hidden layer of a head (biases and the
tiny output layer stay dense, see :func:`prunable`) by magnitude, then fine-tunes the surviving weights. Fine-tuning runs on cached
embeddings of a frozen backbone, so it costs seconds on a CPU instead of full epochs.

Pruned matrices are stored in CSR form: float32 values, int16 column indices (int32 when a layer has more
than 32,767 inputs) and int32 row pointers.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import torch

from perception.ensemble.models import MLPHead, gaussian_nll

SPARSE_SUFFIXES = (".csr_values", ".csr_cols", ".csr_rowptr", ".csr_shape")


def head_weights(head: MLPHead) -> list[torch.Tensor]:
    """The weight matrices of a head, input layer first."""
    return [layer.weight for layer in head.linears]


def prunable(head: MLPHead) -> list[bool]:
    """Which of the head's matrices are pruned: the hidden layers, not the (hidden -> 2) output layer.

    The output layer holds 0.1 % of the weights, but its mean row has weights an order of magnitude smaller than
    its variance row: magnitude pruning empties the mean row and mu collapses to a constant (measured: MAE
    0.3 -> 21 m within three rounds, unrecoverable by fine-tuning).
    """
    n = len(head.linears)
    return [i < n - 1 for i in range(n)]


def init_masks(head: MLPHead) -> list[torch.Tensor]:
    """Masks that keep the head's current nonzeros (all ones for a dense head)."""
    return [(w.detach() != 0).to(torch.bool) for w in head_weights(head)]


def prune_step(head: MLPHead, masks: list[torch.Tensor], fraction: float = 0.5) -> list[torch.Tensor]:
    """Remove floor(fraction * remaining) of every prunable layer's weights, smallest magnitudes first.

    Layer by layer, not by one threshold over the whole head: the layers' weight scales differ (fan-in 256 vs
    128), and a global threshold emptied the small 128 -> 2 output layer (measured: ensemble MAE 0.5 -> 10 m
    after one round). Ties break by position (stable sort). Returns the new masks; zeroes the removed weights.
    """
    if not 0.0 < fraction < 1.0:
        raise ValueError(f"prune fraction must be in (0, 1) (got {fraction})")
    new_masks = []
    with torch.no_grad():
        for w, m, p in zip(head_weights(head), masks, prunable(head)):
            if not p:
                new_masks.append(m)
                continue
            flat_mask = m.flatten()
            alive = torch.nonzero(flat_mask).flatten()
            n_remove = int(fraction * alive.numel())
            order = torch.argsort(w.detach().abs().flatten()[alive], stable=True)
            new_flat = flat_mask.clone()
            new_flat[alive[order[:n_remove]]] = False
            new_m = new_flat.reshape(w.shape)
            w.mul_(new_m)
            new_masks.append(new_m)
    return new_masks


def apply_masks(head: MLPHead, masks: list[torch.Tensor]) -> None:
    with torch.no_grad():
        for w, m in zip(head_weights(head), masks):
            w.mul_(m)


def nonzeros(head: MLPHead) -> int:
    """Nonzero weight-matrix entries plus all biases (what a sparse store must hold)."""
    n = sum(int((w != 0).sum()) for w in head_weights(head))
    return n + sum(int(layer.bias.numel()) for layer in head.linears)


def to_csr(weight: torch.Tensor) -> dict[str, torch.Tensor]:
    """Dense matrix -> CSR tensors (values float32, cols int16/int32, rowptr int32, shape int64)."""
    w = weight.detach().to(torch.float32)
    rows, cols = torch.nonzero(w, as_tuple=True)
    col_dtype = torch.int16 if w.shape[1] <= np.iinfo(np.int16).max else torch.int32
    counts = torch.bincount(rows, minlength=w.shape[0])
    rowptr = torch.zeros(w.shape[0] + 1, dtype=torch.int64)
    rowptr[1:] = torch.cumsum(counts, 0)
    return {
        "csr_values": w[rows, cols].contiguous(),
        "csr_cols": cols.to(col_dtype),
        "csr_rowptr": rowptr.to(torch.int32),
        "csr_shape": torch.tensor(list(w.shape), dtype=torch.int64),
    }


def from_csr(parts: dict[str, torch.Tensor]) -> torch.Tensor:
    """CSR tensors (as from :func:`to_csr`) -> dense float32 matrix."""
    shape = [int(s) for s in parts["csr_shape"]]
    rowptr = parts["csr_rowptr"].to(torch.int64)
    cols = parts["csr_cols"].to(torch.int64)
    vals = parts["csr_values"]
    if rowptr.numel() != shape[0] + 1 or int(rowptr[-1]) != vals.numel() or cols.numel() != vals.numel():
        raise ValueError(f"inconsistent CSR tensors for shape {shape}")
    rows = torch.repeat_interleave(torch.arange(shape[0]), rowptr[1:] - rowptr[:-1])
    dense = torch.zeros(shape, dtype=torch.float32)
    dense[rows, cols] = vals
    return dense


def sparsify_state_dict(state: dict[str, torch.Tensor], prefix: str = "head.") -> dict[str, torch.Tensor]:
    """Replace every head weight matrix under ``prefix`` by its CSR parts (keys ``<name>.csr_*``)."""
    out: dict[str, torch.Tensor] = {}
    for k, v in state.items():
        if k.startswith(prefix) and k.endswith(".weight") and v.ndim == 2:
            for part, t in to_csr(v).items():
                out[f"{k}.{part}"] = t
        else:
            out[k] = v
    return out


def densify_state_dict(state: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    """Inverse of :func:`sparsify_state_dict` (dense state dicts pass through unchanged)."""
    out: dict[str, torch.Tensor] = {}
    groups: dict[str, dict[str, torch.Tensor]] = {}
    for k, v in state.items():
        for suf in SPARSE_SUFFIXES:
            if k.endswith(suf):
                groups.setdefault(k[: -len(suf)], {})[suf[1:]] = v
                break
        else:
            out[k] = v
    for name, parts in groups.items():
        if len(parts) != len(SPARSE_SUFFIXES):
            raise ValueError(f"incomplete CSR entry for {name!r}: has {sorted(parts)}")
        out[name] = from_csr(parts)
    return out


def stored_bytes(state: dict[str, torch.Tensor]) -> int:
    """Bytes of tensor payload as stored (excludes the container's small per-tensor overhead)."""
    return sum(int(t.numel()) * t.element_size() for t in state.values())


def head_stored_bytes(head: MLPHead, sparse: bool) -> int:
    state = {k: v for k, v in head.state_dict().items()}
    return stored_bytes(sparsify_state_dict(state, prefix="") if sparse else state)


@dataclass
class PruneRecord:
    """One row of the paper's Fig. 3: a path after ``iteration`` prune + fine-tune rounds (0 = dense)."""

    path: str
    iteration: int
    nonzeros: int
    dense_params: int
    stored_bytes: int
    dense_bytes: int
    mae_m: float

    def to_dict(self) -> dict[str, Any]:
        return dict(self.__dict__)


@dataclass
class PruneReport:
    records: list[PruneRecord] = field(default_factory=list)
    ensemble_mae_m: list[float] = field(default_factory=list)
    """Ensemble (eq. 7) MAE after each iteration, index 0 = before pruning."""

    def to_dict(self) -> dict[str, Any]:
        return {"records": [r.to_dict() for r in self.records], "ensemble_mae_m": list(self.ensemble_mae_m)}


def finetune_head(
    head: MLPHead,
    z: torch.Tensor,
    y: torch.Tensor,
    masks: list[torch.Tensor],
    epochs: int,
    lr: float,
    batch_size: int = 64,
    seed: int = 0,
) -> None:
    """Fine-tune a (pruned) head on cached embeddings with the NLL of eq. 6, keeping pruned weights at zero.

    The learning rate decays from ``lr`` to 0 over the fine-tuning (cosine): the head starts at a converged
    point, and a constant Adam step there drifts it away (measured: MAE x10 after 6 rounds at 3e-4 constant).
    """
    opt = torch.optim.Adam(head.parameters(), lr=lr)
    gen = torch.Generator().manual_seed(seed)
    head.train()
    steps = epochs * ((len(y) + batch_size - 1) // batch_size)
    step = 0
    for _ in range(epochs):
        perm = torch.randperm(len(y), generator=gen)
        for s in range(0, len(y), batch_size):
            for g in opt.param_groups:
                g["lr"] = lr * 0.5 * (1.0 + math.cos(math.pi * step / steps))
            step += 1
            idx = perm[s : s + batch_size]
            mu, var = head(z[idx])
            loss = gaussian_nll(mu, var, y[idx])
            opt.zero_grad(set_to_none=True)
            loss.backward()
            for w, m in zip(head_weights(head), masks):
                if w.grad is not None:
                    w.grad.mul_(m)
            opt.step()
            apply_masks(head, masks)  # Adam's moments would otherwise revive pruned weights
    head.eval()


def prune_heads(
    heads: dict[str, MLPHead],
    train_z: dict[str, torch.Tensor],
    train_y: torch.Tensor,
    eval_z: dict[str, torch.Tensor],
    eval_d_m: np.ndarray,
    range_m: float,
    iterations: int = 6,
    fraction: float = 0.5,
    finetune_epochs: int = 5,
    lr: float = 3e-4,
    seed: int = 0,
    on_iteration: Callable[[int], None] | None = None,
) -> tuple[PruneReport, dict[str, list[torch.Tensor]]]:
    """Section 5.1's loop on every path's head: prune ``fraction`` then fine-tune, ``iterations`` times.

    ``train_z``/``eval_z`` are the cached embeddings per path; ``train_y`` is d / range_m; ``eval_d_m`` the
    evaluation headways in metres. Returns the per-iteration report and the final masks.
    """
    report = PruneReport()
    masks = {name: init_masks(h) for name, h in heads.items()}
    dense_params = {name: sum(w.numel() for w in head_weights(h)) for name, h in heads.items()}
    dense_bytes = {name: head_stored_bytes(h, sparse=False) for name, h in heads.items()}

    def evaluate(it: int) -> None:
        mus = []
        for name, h in heads.items():
            h.eval()
            with torch.no_grad():
                mu, var = h(eval_z[name])
            mu_m = mu.double().numpy() * range_m
            mus.append((mu_m, var.double().numpy() * range_m**2))
            report.records.append(
                PruneRecord(
                    path=name,
                    iteration=it,
                    nonzeros=nonzeros(h),
                    dense_params=dense_params[name] + sum(int(layer.bias.numel()) for layer in h.linears),
                    stored_bytes=head_stored_bytes(h, sparse=it > 0),
                    dense_bytes=dense_bytes[name],
                    mae_m=float(np.mean(np.abs(mu_m - eval_d_m))),
                )
            )
        mix = np.mean([m for m, _ in mus], axis=0)
        report.ensemble_mae_m.append(float(np.mean(np.abs(mix - eval_d_m))))

    evaluate(0)
    for it in range(1, iterations + 1):
        for k, (name, h) in enumerate(heads.items()):
            masks[name] = prune_step(h, masks[name], fraction)
            finetune_head(
                h, train_z[name], train_y, masks[name], finetune_epochs, lr, seed=seed + 100 * it + k
            )
        evaluate(it)
        if on_iteration is not None:
            on_iteration(it)
    return report, masks
