"""The deep ensemble of section 3.2: three torchvision backbones, MLP heads, the Gaussian mixture (eq. 7).

Each path maps a stereo pair to (mu_i, sigma_i^2) of the headway. Two ways of feeding the pair are implemented:

- ``siamese``: the paper's form (eq. 5d), one backbone embeds each image separately, the head sees [z_l, z_r];
- ``stacked``: the pair enters one backbone as a 6-channel image (one backbone pass per pair instead of two).

Labels are normalised by ``range_m`` inside the networks; everything the public API returns is in metres.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, cast

import numpy as np
import torch
import torchvision.models as tvm
from numpy.typing import NDArray
from torch import nn
from torch.nn import functional as F
from torchvision.models.efficientnet import EfficientNet, MBConvConfig

# torch-free parts, re-exported: every `from perception.ensemble.models import EnsembleSpec` keeps working
from perception.ensemble.spec import BACKBONES as BACKBONES
from perception.ensemble.spec import STEREO_MODES as STEREO_MODES
from perception.ensemble.spec import EnsembleSpec as EnsembleSpec
from perception.ensemble.spec import PathSpec as PathSpec
from perception.ensemble.spec import mixture as mixture

VAR_EPS = 1e-6  # the paper's epsilon in sigma^2 <- eps + softplus(raw), in normalised units


def _set_bn_momentum(module: nn.Module, momentum: float = 0.1) -> None:
    # torchvision's MobileNetV3 uses 0.01, which makes eval-mode statistics trail training by epochs.
    for m in module.modules():
        if isinstance(m, nn.BatchNorm2d):
            m.momentum = momentum


def _efficientnet_features(width_mult: float, depth_mult: float) -> nn.Sequential:
    conf = _partial_mbconv(width_mult, depth_mult)
    net = EfficientNet(conf, dropout=0.0, stochastic_depth_prob=0.0, num_classes=1)
    return net.features


def _partial_mbconv(width_mult: float, depth_mult: float) -> list[MBConvConfig]:
    rows = [  # EfficientNet-B0's stages (expand, kernel, stride, in, out, layers)
        (1, 3, 1, 32, 16, 1),
        (6, 3, 2, 16, 24, 2),
        (6, 5, 2, 24, 40, 2),
        (6, 3, 2, 40, 80, 3),
        (6, 5, 1, 80, 112, 3),
        (6, 5, 2, 112, 192, 4),
        (6, 3, 1, 192, 320, 1),
    ]
    return [MBConvConfig(*r, width_mult=width_mult, depth_mult=depth_mult) for r in rows]


_MNV2_SETTING = (  # torchvision's MobileNetV2 stages: expansion t, channels c, repeats n, stride s
    (1, 16, 1, 1),
    (6, 24, 2, 2),
    (6, 32, 3, 2),
    (6, 64, 4, 2),
    (6, 96, 3, 1),
    (6, 160, 3, 2),
    (6, 320, 1, 1),
)


def fold_batchnorm(module: nn.Module) -> nn.Module:
    """Fold every BatchNorm2d that follows a Conv2d inside a Sequential into the conv (eval-mode inference).

    Same outputs up to rounding, about a third fewer layers to dispatch: batch-1 CPU latency is per-layer bound.
    """
    for child in module.children():
        fold_batchnorm(child)
    if isinstance(module, nn.Sequential):
        names = list(module._modules)
        for a, b in zip(names[:-1], names[1:]):
            conv, bn = module._modules[a], module._modules[b]
            if isinstance(conv, nn.Conv2d) and isinstance(bn, nn.BatchNorm2d):
                module._modules[a] = _fold(conv, bn)
                module._modules[b] = nn.Identity()
    return module


def _fold(conv: nn.Conv2d, bn: nn.BatchNorm2d) -> nn.Conv2d:
    if bn.running_mean is None or bn.running_var is None:
        raise ValueError("fold_batchnorm needs BatchNorm2d layers with running statistics")
    fused = nn.Conv2d(
        conv.in_channels,
        conv.out_channels,
        conv.kernel_size,  # type: ignore[arg-type]
        stride=conv.stride,  # type: ignore[arg-type]
        padding=conv.padding,  # type: ignore[arg-type]
        dilation=conv.dilation,  # type: ignore[arg-type]
        groups=conv.groups,
        bias=True,
    )
    with torch.no_grad():
        scale = bn.weight / torch.sqrt(bn.running_var + bn.eps)  # type: ignore[operator]
        fused.weight.copy_(conv.weight * scale.reshape(-1, 1, 1, 1))
        b0 = conv.bias if conv.bias is not None else torch.zeros_like(bn.running_mean)  # type: ignore[arg-type]
        fused.bias.copy_((b0 - bn.running_mean) * scale + bn.bias)  # type: ignore[operator,union-attr]
    return fused.to(memory_format=torch.channels_last)


def build_backbone(spec: PathSpec) -> nn.Sequential:
    """torchvision feature extractor without its final 1x1 expansion conv (our embedding layer replaces it)."""
    if spec.backbone == "mobilenet_v2":
        setting = [[t, c, max(1, math.ceil(n * spec.depth_mult)), st] for t, c, n, st in _MNV2_SETTING]
        feats = tvm.mobilenet_v2(
            weights=None, width_mult=spec.width_mult, inverted_residual_setting=setting
        ).features
    elif spec.backbone == "mobilenet_v3":
        feats = tvm.mobilenet_v3_small(weights=None, width_mult=spec.width_mult).features
    else:
        feats = _efficientnet_features(spec.width_mult, spec.depth_mult)
    feats = nn.Sequential(*list(feats.children())[:-1])
    if spec.stereo == "stacked":
        first: Any = feats[0]
        stem = first[0]
        if not isinstance(stem, nn.Conv2d):
            raise TypeError(f"unexpected stem {type(stem).__name__} in {spec.backbone}")
        first[0] = nn.Conv2d(
            6,
            stem.out_channels,
            kernel_size=stem.kernel_size,  # type: ignore[arg-type]
            stride=stem.stride,  # type: ignore[arg-type]
            padding=stem.padding,  # type: ignore[arg-type]
            bias=False,
        )
    _set_bn_momentum(feats)
    return feats


class MLPHead(nn.Module):
    """z -> hidden ReLU layers -> (mu_norm, raw); the variance is VAR_EPS + softplus(raw) (section 5.1)."""

    def __init__(self, in_dim: int, hidden: Sequence[int]) -> None:
        super().__init__()
        dims = [in_dim, *hidden, 2]
        self.layers = nn.ModuleList(nn.Linear(a, b) for a, b in zip(dims[:-1], dims[1:]))

    @property
    def linears(self) -> list[nn.Linear]:
        return [cast(nn.Linear, layer) for layer in self.layers]

    def forward(self, z: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        layers = self.linears
        for layer in layers[:-1]:
            z = F.relu(layer(z))
        out = layers[-1](z)
        return out[:, 0], VAR_EPS + F.softplus(out[:, 1])


class HeadwayPath(nn.Module):
    """One ensemble path: backbone -> embedding -> MLP head, in normalised units (d / range_m)."""

    def __init__(self, spec: PathSpec, image_hw: tuple[int, int] = (64, 128)) -> None:
        super().__init__()
        self.spec = spec
        self.backbone = build_backbone(spec)
        in_ch = 6 if spec.stereo == "stacked" else 3
        with torch.no_grad():
            self.backbone.eval()
            fmap = self.backbone(torch.zeros(1, in_ch, *image_hw))
            self.backbone.train()
        # Keep the coarse spatial layout (pooled to at most 2x4): the lead's image row is a strong range cue.
        self.pool_hw = (min(2, fmap.shape[2]), min(4, fmap.shape[3]))
        flat = fmap.shape[1] * self.pool_hw[0] * self.pool_hw[1]
        self.embed = nn.Sequential(nn.Flatten(), nn.Linear(flat, spec.embed_dim), nn.ReLU(inplace=True))
        head_in = spec.embed_dim * (2 if spec.stereo == "siamese" else 1)
        self.head = MLPHead(head_in, spec.hidden)
        # to_input yields channels_last tensors; matching weights avoid a slow mixed-layout conv path on CPU
        self.to(memory_format=torch.channels_last)

    def embedding(self, left: torch.Tensor, right: torch.Tensor) -> torch.Tensor:
        """z^(0) of eq. 5c: what the head reads (cached when only the head is fine-tuned)."""
        if self.spec.stereo == "stacked":
            x = torch.cat([left, right], dim=1)
            return self.embed(F.adaptive_avg_pool2d(self.backbone(x), self.pool_hw))
        b = left.shape[0]
        z = self.embed(F.adaptive_avg_pool2d(self.backbone(torch.cat([left, right], dim=0)), self.pool_hw))
        return torch.cat([z[:b], z[b:]], dim=1)

    def forward(self, left: torch.Tensor, right: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return self.head(self.embedding(left, right))


def gaussian_nll(mu: torch.Tensor, var: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Eq. 6 averaged over the batch: log sigma^2 + (d - mu)^2 / sigma^2."""
    return (torch.log(var) + (target - mu) ** 2 / var).mean()


def to_input(images_u8: NDArray[np.uint8], spec: EnsembleSpec, name: str = "image") -> torch.Tensor:
    """uint8 (B, H, W, 3) -> float32 (B, 3, H, W), normalised, channels_last memory (no copy of the batch)."""
    h, w = spec.image_hw
    a = np.asarray(images_u8)
    if a.dtype != np.uint8 or a.ndim != 4 or a.shape[1:] != (h, w, 3):
        raise ValueError(f"{name} batch must be uint8 of shape (B, {h}, {w}, 3) (got {a.dtype} {a.shape})")
    # permute of an NHWC array is already channels_last; .float() keeps that layout
    t = torch.from_numpy(np.ascontiguousarray(a)).permute(0, 3, 1, 2).float()
    return t.sub_(255.0 * spec.pixel_mean).mul_(1.0 / (255.0 * spec.pixel_std))


class DeepEnsemble(nn.Module):
    """The m-path deep ensemble; implements perception.estimator.HeadwayEstimator.

    ``estimate`` takes uint8 stereo batches (B, H, W, 3) and returns the eq. 7 mixture (mu, var) in metres and
    m^2. Samples with no lead within range are labelled ``range_m`` in training, so free road reads as
    mu close to ``range_m``; callers treat mu >= range_m as "no lead".
    """

    def __init__(self, spec: EnsembleSpec, calibration_scores: NDArray[np.float64] | None = None) -> None:
        super().__init__()
        self.spec = spec
        self.paths = nn.ModuleList(HeadwayPath(p, spec.image_hw) for p in spec.paths)
        scores = (
            np.zeros(0) if calibration_scores is None else np.asarray(calibration_scores, dtype=np.float64)
        )
        self.calibration_scores: NDArray[np.float64] = np.sort(scores)
        self.folded = False
        self.eval()

    def train(self, mode: bool = True) -> DeepEnsemble:
        if mode and getattr(self, "folded", False):
            raise RuntimeError(
                "this ensemble's BatchNorm layers are folded for inference: it cannot be trained"
            )
        return super().train(mode)

    def fold_batchnorm(self) -> DeepEnsemble:
        """Fold BatchNorm into the convolutions for inference (in place; the ensemble can no longer train)."""
        self.eval()
        for path in self.path_modules:
            fold_batchnorm(path.backbone)
        self.folded = True
        return self

    @property
    def path_modules(self) -> list[HeadwayPath]:
        return [cast(HeadwayPath, p) for p in self.paths]

    @property
    def path_names(self) -> list[str]:
        return [p.name for p in self.spec.paths]

    @property
    def range_m(self) -> float:
        return self.spec.range_m

    @property
    def camera(self) -> dict[str, Any]:
        return dict(self.spec.camera)

    @property
    def pixel_mean(self) -> float:
        """Inputs are (x - pixel_mean) / pixel_std with x the image in [0, 1]."""
        return self.spec.pixel_mean

    @property
    def pixel_std(self) -> float:
        return self.spec.pixel_std

    def set_calibration_scores(self, scores: NDArray[np.float64]) -> None:
        scores = np.asarray(scores, dtype=np.float64)
        if scores.ndim != 1 or not np.all(np.isfinite(scores)):
            raise ValueError(f"calibration scores must be a finite 1-D array (got shape {scores.shape})")
        self.calibration_scores = np.sort(scores)

    def preprocess(
        self, left_u8: NDArray[np.uint8], right_u8: NDArray[np.uint8]
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """uint8 (B, H, W, 3) pair -> normalised float tensors (B, 3, H, W) in channels_last memory."""
        out = [to_input(img, self.spec, name) for name, img in (("left", left_u8), ("right", right_u8))]
        if out[0].shape[0] != out[1].shape[0]:
            raise ValueError(f"left and right batch sizes differ ({out[0].shape[0]} vs {out[1].shape[0]})")
        return out[0], out[1]

    def forward_tensors(
        self, left_t: torch.Tensor, right_t: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """Differentiable per-path (mu (B, m), var (B, m)) in metres and m^2 (FGSM differentiates this)."""
        mus, vars_ = [], []
        for path in self.path_modules:
            mu, var = path(left_t, right_t)
            mus.append(mu)
            vars_.append(var)
        r = self.spec.range_m
        return torch.stack(mus, dim=1) * r, torch.stack(vars_, dim=1) * (r * r)

    def predict_paths(
        self, left_u8: NDArray[np.uint8], right_u8: NDArray[np.uint8], batch_size: int = 256
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Per-path (mu (B, m), var (B, m)) as float64 numpy, evaluated in eval mode in chunks."""
        n = len(left_u8)
        mus = np.empty((n, len(self.paths)))
        vars_ = np.empty((n, len(self.paths)))
        was_training = self.training
        if was_training:  # eval()/train() walk every submodule: costly at batch 1, so only when needed
            self.eval()
        with torch.inference_mode():
            for s in range(0, n, batch_size):
                lt, rt = self.preprocess(left_u8[s : s + batch_size], right_u8[s : s + batch_size])
                mu, var = self.forward_tensors(lt, rt)
                mus[s : s + batch_size] = mu.double().numpy()
                vars_[s : s + batch_size] = var.double().numpy()
        if was_training:
            self.train()
        return mus, vars_

    def estimate(
        self, left_u8: NDArray[np.uint8], right_u8: NDArray[np.uint8]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Eq. 7 mixture (mu (B,), var (B,)) in metres and m^2."""
        mus, vars_ = self.predict_paths(left_u8, right_u8)
        return mixture(mus, vars_)

    def scores(
        self, left_u8: NDArray[np.uint8], right_u8: NDArray[np.uint8], headway_m: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        """Normalised nonconformity scores |mu - d| / sigma of the mixture (Prop. 1), unsorted."""
        mu, var = self.estimate(left_u8, right_u8)
        return np.abs(mu - np.asarray(headway_m, dtype=np.float64)) / np.sqrt(var)


def count_params(module: nn.Module) -> int:
    return sum(int(p.numel()) for p in module.parameters())


def param_bytes(module: nn.Module) -> int:
    return sum(int(p.numel()) * p.element_size() for p in module.parameters())
