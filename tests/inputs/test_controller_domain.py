"""A controller's SR_rd replaces the vehicle's: it is held to the vehicle's domain.

Issue 19: an SR_rd of 1e300 or 5e-324 in a controller file hung ``loop``,
``sensitivity`` and ``locus --vary``; every command that closes a loop around
a vehicle now refuses it in one line naming the controller file and
``SR_rd``, exit 2, before any work. Inside the domain the loop is closed as
before (the vehicle's check, :func:`booster_sym.inputs.vehicle.check_domain`,
is the second route: the same vehicle file with that SR_rd is refused).
"""

from __future__ import annotations

import dataclasses

import pytest
from helpers import run

from booster_sym.feedback.loop import Loop
from booster_sym.inputs.controller import ControllerError, check_with, load_controller
from booster_sym.inputs.vehicle import VehicleError, builtin_vehicle, check_domain
from booster_sym.numeric.model import BoosterModel


def _controller(tmp_path, SR: float):
    path = tmp_path / "c.toml"
    path.write_text(f'name = "c"\nS_oc = -1.0\nSR_rd = {SR!r}\n', encoding="utf-8")
    return path


@pytest.mark.parametrize("SR", [1e300, 5e-324, 1e5])
def test_outside_the_domain_is_refused_as_the_vehicle_would_be(tmp_path, SR) -> None:
    v = builtin_vehicle()
    with pytest.raises(VehicleError, match="SR_rd"):  # the second route
        check_domain(dataclasses.replace(v, SR_rd=SR))
    path = _controller(tmp_path, SR)
    c = load_controller(path)
    with pytest.raises(ControllerError, match=r"c.toml: SR_rd: with the vehicle"):
        check_with(c, v)
    with pytest.raises(ControllerError):
        Loop(BoosterModel(v), c)


@pytest.mark.parametrize("command", [
    ["loop", "example"], ["sensitivity", "example"], ["analyze", "example"],
    ["locus", "example", "--vary", "S_oc", "--from", "-1", "--to", "-0.5"],
    ["montecarlo", "example", "--dispersions", "example", "--samples", "5"],
    ["placement", "example_shapes"],
])
def test_every_loop_command_refuses_it(tmp_path, capsys, monkeypatch, command):
    monkeypatch.chdir(tmp_path)
    path = _controller(tmp_path, 1e300)
    code, out, err = run(capsys, *command, "--controller", str(path))
    assert code == 2 and out == "", err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and f"{path}: SR_rd: " in lines[0]
    assert list(tmp_path.iterdir()) == [path]  # nothing written


def test_inside_the_domain_the_loop_is_closed(tmp_path) -> None:
    v = builtin_vehicle()
    c = load_controller(_controller(tmp_path, 0.2))
    check_with(c, v)
    loop = Loop(BoosterModel(v), c)
    assert loop.model.constant("SR_rd") == 0.2
