"""Time one conformal tube MPC step against bare PIQP, PyDrake, OSQP and DAQP on the same QPs.

Our step is `ConformalTubeMPC.solve` (build the numbers, PIQP update + solve -- twice when the safety floor's QP is
infeasible --, status gate, alpha_hat, Plan). Bare PIQP replays, with the same settings, exactly the solver calls our
controller made at each state (the same `update` arguments, one or two `solve`s), recorded along a random walk of
states by a separate controller instance; so ours / bare is our overhead alone. The other peers solve the QP whose
solution our step applied (the floor QP, or the paper QP after a fallback; one solve each: conservative for the
PyDrake ratio). Each peer is built once and only gets new numbers per step, and all peers run interleaved in one
process (a fresh random order each step) so that clock drift and cache effects hit them alike. Peers that are not installed
are skipped with a note (``pip install -e ".[bench]"`` installs them).

Targets (issue 2): ours within 1.3x of bare PIQP; at least 3x faster than PyDrake (the paper's solver).

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/qp.py [--steps 3000] [--seed 0] [--paper]
"""

from __future__ import annotations

import os
import sys

os.environ.setdefault("OMP_NUM_THREADS", "1")
# Run as a script, Python puts benchmarks/ first on sys.path, where benchmarks/perception.py would shadow the
# perception package that control imports.
if sys.path and os.path.abspath(sys.path[0] or ".") == os.path.dirname(os.path.abspath(__file__)):
    del sys.path[0]

import argparse  # noqa: E402
import dataclasses  # noqa: E402
import math  # noqa: E402
import time  # noqa: E402
from collections.abc import Callable  # noqa: E402
from typing import Any  # noqa: E402

import numpy as np  # noqa: E402
import piqp  # noqa: E402

from control import ConformalTubeMPC, MPCSettings, SafeTubeMPC, SafeTubeSettings  # noqa: E402
from perception.synthetic import HeteroscedasticErrorModel  # noqa: E402

BIG = 1e20  # stands in for infinity where a solver wants finite bounds


def random_walk(n: int, rng: np.random.Generator) -> list[tuple[np.ndarray, np.ndarray, float]]:
    """States (xbar0, r0, a_prev) along a random walk that stays in the ACC envelope."""
    x = np.array([30.0, 0.0, 12.0])
    sig, sig_d = 0.8, 1.2
    a_prev = 0.0
    out = []
    for _ in range(n):
        x = x + rng.normal(0.0, [0.8, 0.3, 0.2])
        x[0] = np.clip(x[0], 12.0, 70.0)
        x[1] = np.clip(x[1], -6.0, 6.0)
        x[2] = np.clip(x[2], 0.5, 19.5)
        sig = float(np.clip(sig * math.exp(rng.normal(0, 0.1)), 0.2, 3.0))
        sig_d = float(np.clip(sig_d * math.exp(rng.normal(0, 0.1)), 0.3, 5.0))
        a_prev = float(np.clip(a_prev + rng.normal(0, 0.5), -6, 6))
        out.append((x.copy(), np.array([sig, sig_d, 0.0]), a_prev))
    return out


SUMO_SCENARIOS = (
    "paper_experiment",
    "emergency_stop",
    "hard_brake",
    "cut_in",
    "highway_traffic",
    "steady_following",
)
"""Shipped scenarios whose closed-loop states ``--states sumo`` replays (clear weather, noisy perception)."""


def sumo_states(
    n: int, names: tuple[str, ...] = SUMO_SCENARIOS
) -> list[tuple[np.ndarray, np.ndarray, float]]:
    """The states (xbar0, r0, a_prev) that the control loop fed the default controller (safe_tube, noisy
    perception) in real SUMO runs of the shipped scenarios, concatenated and repeated to n."""
    from pathlib import Path

    from cosim.loop import run_scenario
    from cosim.scenario import load_scenario

    root = Path(__file__).resolve().parents[1] / "sumo_scenarios"
    out: list[tuple[np.ndarray, np.ndarray, float]] = []
    solve = SafeTubeMPC.solve

    def recording(self, xbar0, r0, a_prev, **kw):
        out.append((np.array(xbar0, dtype=float), np.array(r0, dtype=float), float(a_prev)))
        return solve(self, xbar0, r0, a_prev, **kw)

    SafeTubeMPC.solve = recording  # type: ignore[method-assign]
    try:
        for name in names:
            sc = load_scenario(root / f"{name}.toml").with_overrides(
                controller="safe_tube", perception="noisy"
            )
            run_scenario(sc)
    finally:
        SafeTubeMPC.solve = solve  # type: ignore[method-assign]
    return [out[i % len(out)] for i in range(n)]


class Peer:
    name = ""

    def step(self, i: int) -> Any:
        """The timed part: new numbers, solve, read the solution."""
        raise NotImplementedError

    def solution(self, out: Any) -> np.ndarray:
        """(a0, a1, a2, ...) from what step returned (not timed)."""
        return np.asarray(out, dtype=float)


class Ours(Peer):
    name = "ours (ConformalTubeMPC.solve)"

    def __init__(self, settings, scores, states):
        self.mpc = ConformalTubeMPC(settings, scores)
        self.states = states

    def step(self, i):
        x, r, a = self.states[i]
        return self.mpc.solve(x, r, a)

    def solution(self, out):
        return np.append(out.accel, out.qhat) if out.ok else np.full(4, np.nan)


class OursVariant(Peer):
    """Another controller (or the same with other settings) on the same states, for a same-run ratio."""

    def __init__(self, name, mpc, states):
        self.name = name
        self.mpc = mpc
        self.states = states

    def step(self, i):
        x, r, a = self.states[i]
        return self.mpc.solve(x, r, a)

    def solution(self, out):
        return np.full(4, np.nan)  # a different QP: no accuracy comparison


class OwnAprev(OursVariant):
    """A controller fed its own previous command as a_prev (as the control loop does), on the same states: what
    a controller with a jerk limit sees; the random walk's a_prev jumps 5 m/s^3 on average per 0.1 s step."""

    def __init__(self, name, mpc, states):
        super().__init__(name, mpc, states)
        self.a_prev = 0.0

    def step(self, i):
        x, r, _ = self.states[i]
        plan = self.mpc.solve(x, r, self.a_prev)
        self.a_prev = plan.command
        return plan


class BarePiqp(Peer):
    name = "bare PIQP (same calls: update + solve)"

    def __init__(self, settings, setup_kw, calls):
        self.calls = calls
        self.s = piqp.DenseSolver()
        self.s.settings.eps_abs = settings.solver_eps_abs
        self.s.settings.eps_rel = settings.solver_eps_rel
        self.s.settings.max_iter = settings.solver_max_iter
        self.s.settings.preconditioner_iter = settings.solver_preconditioner_iter
        self.s.settings.preconditioner_reuse_on_update = settings.solver_preconditioner_reuse
        self.s.settings.verbose = False
        self.s.setup(**setup_kw)

    def step(self, i):
        s = self.s
        for args in self.calls[i]:  # one or two updates per step (positional, as ours), each with a solve
            s.update(*args)
            s.solve()
        return s.result.x


UPDATE_ARGS = ("P", "c", "A", "b", "G", "h_l", "h_u", "x_l", "x_u")
"""`piqp.DenseSolver.update`'s parameters in order (our controller passes them positionally)."""


def _positional(named: dict[str, Any]) -> tuple[np.ndarray | None, ...]:
    """Copies of an update's arrays in positional order, None where not given."""
    return tuple(None if named.get(k) is None else np.array(named[k], order="F") for k in UPDATE_ARGS)


class _Recorder:
    """Stands in for our controller's PIQP solver and records every call (copies of the arrays)."""

    def __init__(self, real):
        self._real = real
        self.settings = real.settings
        self.setup_kw: dict[str, np.ndarray] = {}
        self.step_calls: list[tuple[np.ndarray | None, ...]] = []

    def setup(self, **kw):
        self.setup_kw = {k: np.array(v, order="F") for k, v in kw.items()}
        self._real.setup(**kw)

    def update(self, *args, **kw):
        named = {k: v for k, v in zip(UPDATE_ARGS, args) if v is not None} | kw
        self.step_calls.append(_positional(named))
        self._real.update(**named)

    def solve(self):
        return self._real.solve()

    @property
    def result(self):
        return self._real.result


class Drake(Peer):
    def __init__(self, qps):
        from pydrake.solvers import MathematicalProgram, Solve

        self._solve = Solve
        self.qps = qps
        q = qps[0]
        prog = MathematicalProgram()
        self.z = prog.NewContinuousVariables(4, "z")
        self.cost = prog.AddQuadraticCost(q["P"], q["c"], self.z, is_convex=True)
        self.lin = prog.AddLinearConstraint(q["G"], np.full(9, -np.inf), q["h_u"], self.z)
        self.box = prog.AddBoundingBoxConstraint(q["x_l"], np.minimum(q["x_u"], BIG), self.z)
        self.prog = prog
        res = Solve(prog)
        self.name = f"PyDrake Solve ({res.get_solver_id().name()})"

    def step(self, i):
        q = self.qps[i]
        self.cost.evaluator().UpdateCoefficients(q["P"], q["c"])
        self.lin.evaluator().UpdateCoefficients(q["G"], np.full(9, -np.inf), q["h_u"])
        self.box.evaluator().set_bounds(q["x_l"], np.minimum(q["x_u"], BIG))
        res = self._solve(self.prog)
        return res.GetSolution(self.z)


class Osqp(Peer):
    name = "OSQP (update + solve, default tolerances)"

    def __init__(self, qps):
        import osqp
        from scipy import sparse

        self.qps = qps
        q = qps[0]
        nz = 4
        # A = [G; I] with the qhat column kept structurally dense so that only values change.
        A = np.vstack([q["G"], np.eye(nz)])
        mask = np.ones_like(A, dtype=bool)
        mask[9:] = np.eye(nz, dtype=bool)
        rows, cols = np.nonzero(mask.T)  # column-major order, as CSC stores it
        self._idx = (cols, rows)
        Acsc = sparse.csc_matrix((A[cols, rows], (cols, rows)), shape=A.shape)
        Acsc.data = A[cols, rows]
        P = sparse.triu(sparse.csc_matrix(q["P"]), format="csc")
        self.s = osqp.OSQP()
        self.s.setup(P=P, q=q["c"], A=Acsc, l=self._l(q), u=self._u(q), verbose=False)

    @staticmethod
    def _l(q):
        return np.concatenate([np.full(9, -np.inf), q["x_l"]])

    @staticmethod
    def _u(q):
        return np.concatenate([q["h_u"], q["x_u"]])

    def step(self, i):
        q = self.qps[i]
        A = np.vstack([q["G"], np.eye(4)])
        self.s.update(q=q["c"], l=self._l(q), u=self._u(q), Ax=A[self._idx])
        return self.s.solve().x


class Daqp(Peer):
    name = "DAQP (daqp.solve, eps_prox auto)"

    def __init__(self, qps):
        import daqp

        self._solve = daqp.solve
        self.qps = qps

    def step(self, i):
        q = self.qps[i]
        up = np.concatenate([np.minimum(q["x_u"], BIG), q["h_u"]])
        lo = np.concatenate([np.maximum(q["x_l"], -BIG), np.full(9, -BIG)])
        x, _, flag, _ = self._solve(q["P"], q["c"], q["G"], up, lo, np.zeros(13, dtype=np.int32), eps_prox=-1)
        return x


def _piqp_only(scores: np.ndarray) -> SafeTubeMPC:
    """safe_tube without its active-set solve (``active_set_tries = 0``): PIQP solves every full QP."""
    mpc = SafeTubeMPC(SafeTubeSettings(), scores)
    mpc.active_set_tries = 0
    return mpc


def _try(name: str, make: Callable[[], Peer], notes: list[str]) -> Peer | None:
    try:
        return make()
    except ImportError as exc:
        notes.append(f"{name}: skipped, not installed ({exc.name}); pip install -e '.[bench]'")
    return None


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--warmup", type=int, default=200)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--paper", action="store_true", help="the paper's QP: qhat_cap=None, alpha_floor=None")
    ap.add_argument("--preconditioner-iter", type=int, default=MPCSettings().solver_preconditioner_iter)
    ap.add_argument(
        "--peers",
        default="drake,osqp,daqp",
        help="comma-separated optional peers (ours and bare PIQP always run): drake, osqp, daqp, and "
        "reuse (ours with PIQP's preconditioner_reuse_on_update), safe_tube (the default controller, "
        "same states), safe_tube_own (fed its own a_prev), safe_tube_piqp (without its active-set solve), "
        "conformal_tube_own",
    )
    ap.add_argument(
        "--states",
        choices=("random_walk", "sumo"),
        default="random_walk",
        help="random_walk: random states in the ACC envelope (harsh: many emergencies, a_prev random); sumo: "
        "the states the loop fed safe_tube in SUMO runs of "
        + ", ".join(SUMO_SCENARIOS)
        + " (noisy perception)",
    )
    args = ap.parse_args(argv)

    kw = {"qhat_cap": None, "alpha_floor": None} if args.paper else {}
    settings = MPCSettings(solver_preconditioner_iter=args.preconditioner_iter, **kw)
    rng = np.random.default_rng(args.seed)
    scores = HeteroscedasticErrorModel().calibration_scores(10_000, rng)
    n = args.steps + args.warmup
    states = random_walk(n, rng) if args.states == "random_walk" else sumo_states(n)
    # Record the exact solver calls and QP numbers our controller makes at every state (a separate instance).
    rec = ConformalTubeMPC(settings, scores)
    recorder = _Recorder(rec._solver)
    rec._solver = recorder
    qps: list[dict[str, Any]] = []
    calls: list[list[tuple[np.ndarray | None, ...]]] = []
    ref = np.empty((n, 4))
    solved = np.zeros(n, dtype=bool)
    n_solves = np.zeros(n, dtype=int)
    floor_held = np.zeros(n, dtype=bool)
    for i, (x, r, a) in enumerate(states):
        recorder.step_calls = []
        p = rec.solve(x, r, a)
        calls.append(recorder.step_calls)
        qps.append(rec.qp_data())
        solved[i] = p.ok or p.status.value == "contingency_qhat_negative"
        n_solves[i], floor_held[i] = p.solves, p.floor_active
        ref[i] = recorder.result.x

    notes: list[str] = []
    peers: list[Peer] = [Ours(settings, scores, states), BarePiqp(settings, recorder.setup_kw, calls)]
    optional = {"drake": ("PyDrake", lambda: Drake(qps)), "osqp": ("OSQP", lambda: Osqp(qps))}
    optional["daqp"] = ("DAQP", lambda: Daqp(qps))
    reuse_settings = dataclasses.replace(settings, solver_preconditioner_reuse=True)
    optional["reuse"] = (
        "ours, preconditioner reuse",
        lambda: OursVariant(
            "ours, preconditioner_reuse_on_update", ConformalTubeMPC(reuse_settings, scores), states
        ),
    )
    optional["safe_tube"] = (
        "safe_tube",
        lambda: OursVariant("safe_tube (SafeTubeMPC.solve)", SafeTubeMPC(SafeTubeSettings(), scores), states),
    )
    optional["safe_tube_own"] = (
        "safe_tube, own a_prev",
        lambda: OwnAprev("safe_tube, own a_prev", SafeTubeMPC(SafeTubeSettings(), scores), states),
    )
    optional["safe_tube_piqp"] = (
        "safe_tube, PIQP only",
        lambda: OursVariant("safe_tube, PIQP only (no active-set solve)", _piqp_only(scores), states),
    )
    optional["conformal_tube_own"] = (
        "ours, own a_prev",
        lambda: OwnAprev("ours, own a_prev", ConformalTubeMPC(settings, scores), states),
    )
    for key in [k.strip() for k in args.peers.split(",") if k.strip()]:
        if key not in optional:
            raise SystemExit(f"--peers: unknown peer {key!r}; valid: {', '.join(optional)}")
        name, make = optional[key]
        p = _try(name, make, notes)
        if p is not None:
            peers.append(p)

    times = {p.name: np.empty(args.steps) for p in peers}
    err = {p.name: 0.0 for p in peers}
    # A fresh random order each step: a fixed cyclic rotation keeps bare PIQP right after ours in almost every step,
    # so it would find PIQP's code and data warm from our call; shuffling gives every peer the same neighbours.
    shuffle_rng = np.random.default_rng(args.seed + 1)
    for i in range(n):
        for j in shuffle_rng.permutation(len(peers)):
            peer = peers[j]
            t0 = time.perf_counter_ns()
            out = peer.step(i)
            dt = time.perf_counter_ns() - t0
            if i >= args.warmup:
                times[peer.name][i - args.warmup] = dt * 1e-3
                if solved[i] and ref[i, 3] >= 0 and not isinstance(peer, OursVariant):
                    err[peer.name] = max(
                        err[peer.name], float(np.max(np.abs(peer.solution(out)[:3] - ref[i, :3])))
                    )

    print(
        f"QP benchmark: {args.steps} steps (+{args.warmup} warm-up), interleaved, OMP_NUM_THREADS="
        f"{os.environ.get('OMP_NUM_THREADS')}; states: {args.states}; {int(solved.sum())}/{n} solved or qhat<0"
    )
    print(
        f"settings: qhat_cap={settings.qhat_cap!r}, alpha_floor={settings.alpha_floor!r}, "
        f"preconditioner_iter={settings.solver_preconditioner_iter}; floor held {int(floor_held.sum())}/{n}, "
        f"two solves {int((n_solves == 2).sum())}/{n}"
    )
    print(f"{'peer':48s} {'median us':>10s} {'p99 us':>9s} {'max |a - ours|':>15s}")
    med = {k: float(np.median(v)) for k, v in times.items()}
    for k, v in times.items():
        e = "(other QP)" if k.startswith(("safe_tube", "ours, ")) else f"{err[k]:.2e}"
        print(f"{k:48s} {med[k]:10.1f} {np.percentile(v, 99):9.1f} {e:>15s}")
    p99 = {k: float(np.percentile(v, 99)) for k, v in times.items()}
    ours, bare = peers[0].name, peers[1].name
    print(
        f"ratio ours / bare PIQP: median {med[ours] / med[bare]:.2f} (target <= 1.3), "
        f"p99 {p99[ours] / p99[bare]:.2f}; our overhead {med[ours] - med[bare]:.1f} us (median)"
    )
    for k in med:
        if k.startswith("PyDrake"):
            print(
                f"ratio PyDrake / ours: median {med[k] / med[ours]:.2f} (target >= 3), p99 {p99[k] / p99[ours]:.2f}"
            )
    for k in med:
        if k not in (ours, bare) and not k.startswith("PyDrake"):
            print(
                f"ratio {k.split(' (')[0]} / ours: median {med[k] / med[ours]:.2f}, p99 {p99[k] / p99[ours]:.2f}"
            )
    for note in notes:
        print("note:", note)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
