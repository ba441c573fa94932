"""One registry per kind: the generic class, and that validation, the CLI and the factories read the same one."""

from __future__ import annotations

import dataclasses

import pytest

from perception.registry import Registry, UnknownNameError


def test_registry_registers_lists_defaults_and_refuses() -> None:
    r: Registry[int] = Registry("widget")
    assert r.register("a", 1, summary="first") == 1

    @r.register("b", default=True, kind_fact=3)
    def b() -> int:
        """Second widget."""
        return 2

    assert r.names() == ("a", "b") and list(r) == ["a", "b"] and len(r) == 2 and "a" in r
    assert (
        r.default == "b"
        and r.entry("b").summary == "Second widget."
        and r.entry("b").meta == {"kind_fact": 3}
    )
    with pytest.raises(UnknownNameError, match=r"unknown widget 'c' \(valid: a, b\)"):
        r.get("c")
    with pytest.raises(ValueError, match="widget 'a' is already registered"):
        r.register("a", 5)
    r.register("a", 5, replace=True)
    assert r.get("a") == 5
    r.set_default("a")
    assert r.default == "a"
    with pytest.raises(LookupError, match="no gadget is registered"):
        _ = Registry[int]("gadget").default


def test_controllers_one_registry_for_factory_scenario_and_cli() -> None:
    from control import CONTROLLERS, MPCSettings, make_controller
    from cosim.commands.run import register
    from cosim.controllers import make_controllers

    assert {"conformal_tube", "fixed_alpha_tube", "nominal", "sumo_acc"} <= set(CONTROLLERS.names())
    assert CONTROLLERS.entry("sumo_acc").meta["external"]
    import numpy as np

    scores = np.linspace(0.0, 3.0, 200)
    # a controller registered in one place is buildable, valid in scenarios and offered by the CLI
    CONTROLLERS.register("test_nominal_copy", CONTROLLERS.get("nominal"), options=())
    try:
        assert make_controller("test_nominal_copy", MPCSettings(), scores) is not None
        assert make_controllers("test_nominal_copy", ["e"], scores)["e"].mpc is not None
        import argparse

        sub = argparse.ArgumentParser().add_subparsers()
        register(sub)
        p = sub.choices["run"]
        ctrl = next(a for a in p._actions if a.dest == "controller")
        assert "test_nominal_copy" in ctrl.choices
    finally:
        CONTROLLERS._entries.pop("test_nominal_copy")
    with pytest.raises(UnknownNameError, match=r"unknown controller 'lqr' \(valid: conformal_tube"):
        make_controllers("lqr", ["e"], scores)


def test_providers_registry_builds_and_refuses() -> None:
    from cosim.providers import PROVIDERS, make_provider

    assert PROVIDERS.names()[:3] == ("ensemble", "oracle", "noisy") and PROVIDERS.default == "ensemble"
    p = make_provider("oracle", n_egos=1, step_s=0.1, seed=0)
    assert p.name == "oracle"
    with pytest.raises(UnknownNameError, match=r"unknown perception provider 'lidar' \(valid: ensemble"):
        make_provider("lidar", n_egos=1, step_s=0.1, seed=0)


def test_make_effect_refuses_an_unknown_weather_kind() -> None:
    from cosim.render import CameraSpec, WeatherSpec
    from cosim.render.weather import EFFECTS, NightEffect, make_effect

    assert EFFECTS.names() == ("clear", "rain", "night", "rain_night", "fog", "glare")
    assert isinstance(make_effect(WeatherSpec("night", 0.5), CameraSpec()), NightEffect)
    with pytest.raises(ValueError, match=r"WeatherSpec.kind must be one of"):
        WeatherSpec("hail", 0.5)
    spec = WeatherSpec("rain", 0.5)
    object.__setattr__(spec, "kind", "hail")  # bypass the spec's own check: make_effect must not render night
    with pytest.raises(
        UnknownNameError,
        match=r"unknown weather kind 'hail' \(valid: clear, rain, night, rain_night, fog, glare\)",
    ):
        make_effect(spec, CameraSpec())


def test_a_registered_weather_effect_is_valid_in_a_scenario(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from pathlib import Path

    from cosim.render.weather import EFFECTS, WeatherEffect
    from cosim.scenario import load_scenario

    net = Path(__file__).resolve().parent.parent / "sumo_scenarios" / "networks" / "highway.net.xml"
    base = f'network = "{net}"\n[[ego]]\nlane = 1\n[lead]\nstart_position_m = 150.0\n'

    EFFECTS.register("test_haze", WeatherEffect)
    try:
        p = tmp_path / "h.toml"
        p.write_text(base + '\n[weather]\nkind = "test_haze"\nintensity = 0.3\n')
        assert load_scenario(p).weather.kind == "test_haze"
    finally:
        EFFECTS._entries.pop("test_haze")


def test_models_registry_reads_cards_without_torch() -> None:
    from perception.models import MODELS, model_dir, n_calibration, trained_camera

    assert "paper" in MODELS and model_dir("paper").joinpath("model_card.json").is_file()
    assert n_calibration("paper") == 10_000
    from cosim.render import CameraSpec

    assert trained_camera("paper") == {k: v for k, v in dataclasses.asdict(CameraSpec()).items()}
    with pytest.raises(UnknownNameError, match=r"unknown ensemble model 'nope' \(valid: paper"):
        model_dir("nope")
