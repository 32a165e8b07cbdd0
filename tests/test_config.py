"""Config composition and validation: bad keys and values fail at start and name the valid options."""

from __future__ import annotations

import io
import json
from pathlib import Path

import hydra
import numpy as np
import omegaconf._utils
import pytest
import yaml
from master_support import cli, run_outputs
from omegaconf import OmegaConf

from vafts_cosim.config.compose import CONF_DIR, OMEGACONF_LOADER, libyaml_loader, load_config
from vafts_cosim.config.packing import controller_vector, initial_state, model_error, plant_vector, wall_vector
from vafts_cosim.controllers.controller import CTRL_PARAMS
from vafts_cosim.errors import ConfigError


def test_default_config_packs_every_vector(paper_cfg):
    assert plant_vector(paper_cfg)[:10] == pytest.approx(np.asarray(paper_cfg.plant.k))
    assert plant_vector(paper_cfg)[10] == pytest.approx(3 * np.pi / 180)
    assert initial_state(paper_cfg)[2] == 0.55
    assert wall_vector(paper_cfg)[4:].tolist() == [0.0, 0.0]  # contact disabled: zero stiffness, damping
    p = CTRL_PARAMS.unpack(controller_vector(paper_cfg))
    assert p["kc2"].tolist() == [2, 2, 2] and p["zeta"][0] == pytest.approx(7 / 3)


def test_unknown_group_option_lists_the_available_ones():
    with pytest.raises(ConfigError, match=r"(?s)Available options in 'controller'.*aftsmc.*smc"):
        load_config(["controller=pid"])


def test_unknown_override_key_is_refused_with_the_valid_keys():
    valid = "duration, isolate, math, max_halvings, minor_tol, on_discard, step, substeps"
    with pytest.raises(ConfigError, match=rf"(?s)stepp.*valid keys at sim: {valid}"):
        load_config(["sim.stepp=1e-5"])


def test_unknown_key_in_a_user_config_file_is_refused(tmp_path):
    (tmp_path / "scenario").mkdir()
    text = (CONF_DIR / "scenario" / "paper_q055.yaml").read_text().replace("name: paper_q055", "name: mine\nq_zero: 1")
    (tmp_path / "scenario" / "mine.yaml").write_text(text)
    with pytest.raises(ConfigError, match=r"(?s)q_zero.*valid keys at scenario: contact, name, q0, qd0"):
        load_config([f"hydra.searchpath=[file://{tmp_path}]", "scenario=mine"])


def test_bad_enum_value_names_the_valid_values():
    with pytest.raises(ConfigError, match=r"(?s)smooth.*continuous.*printed"):
        load_config(["controller.switching_form=smooth"])


def test_wrong_type_is_refused():
    with pytest.raises(ConfigError, match="substeps"):
        load_config(["sim.substeps=two"])


def test_wrong_vector_length_names_the_field():
    with pytest.raises(ConfigError, match=r"controller\.aftsmc\.kc1 = \[1\.5, 1\.5\]: must have 3 elements"):
        load_config(["controller.aftsmc.kc1=[1.5,1.5]"])


def test_zero_wall_normal_is_refused():
    with pytest.raises(ConfigError, match=r"scenario\.contact\.normal = \[0\.0, 0\.0, 0\.0\]: .*not all zero"):
        load_config(["scenario.contact.normal=[0,0,0]"])


def test_without_mismatch_the_controller_model_is_the_plant_bit_for_bit(paper_cfg):
    p = CTRL_PARAMS.unpack(controller_vector(paper_cfg))
    assert np.array_equal(p["model_k"], np.asarray(paper_cfg.plant.k, float))


def test_seeded_mismatch_draws_within_its_size_and_repeats_with_its_seed():
    """docs/model.md D24: e = size * U(-1, 1)^10 from numpy's default_rng(seed)."""
    cfg = load_config(["mismatch=seeded", "controller.model.mismatch.size=0.2", "controller.model.mismatch.seed=7"])
    e = np.random.default_rng(7).uniform(-1.0, 1.0, 10) * 0.2
    assert np.array_equal(model_error(cfg), e) and np.abs(e).max() <= 0.2 and np.abs(e).min() > 0
    k = CTRL_PARAMS.unpack(controller_vector(cfg))["model_k"]
    assert k == pytest.approx(np.asarray(cfg.plant.k) * (1 + e), rel=1e-15)
    other = load_config(["mismatch=seeded", "controller.model.mismatch.size=0.2", "controller.model.mismatch.seed=8"])
    assert not np.array_equal(model_error(other), e)


def test_fixed_mismatch_scales_along_its_direction():
    cfg = load_config(["mismatch=fixed", "controller.model.mismatch.size=-0.2"])
    k = CTRL_PARAMS.unpack(controller_vector(cfg))["model_k"]
    assert k[0] == pytest.approx(1.4384e-3, rel=1e-12) and k[6] == pytest.approx(0.5216e-3, rel=1e-12)  # 0.8 k
    with pytest.raises(ConfigError, match=r"mismatch\.direction = \[1\.0, 0\.0, 1\.0\]: must have 10 elements"):
        load_config(["mismatch=fixed", "controller.model.mismatch.direction=[1,0,1]"])
    with pytest.raises(ConfigError, match=r"mismatch\.size = 1\.5: must be in \(-1, 1\)"):
        load_config(["mismatch=seeded", "controller.model.mismatch.size=1.5"])


@pytest.mark.slow
def test_a_run_logs_the_model_its_controller_used(tmp_path):
    """Through vafts-sim: the run metadata names the relative error and the k the controller ran with."""
    out = tmp_path / "run"
    proc = cli(
        "mismatch=seeded", "controller.model.mismatch.seed=3", "sim.duration=0.01", f"hydra.run.dir={out}", cwd=tmp_path
    )
    assert proc.returncode == 0, proc.stderr
    logged = json.loads(run_outputs(out)[2]["run"]["controller_model"])
    e = np.random.default_rng(3).uniform(-1.0, 1.0, 10) * 0.1
    assert logged["relative_error"] == pytest.approx(e.tolist(), rel=1e-15)
    assert logged["k"] == pytest.approx((np.asarray(load_config().plant.k) * (1 + e)).tolist(), rel=1e-15)


#: every YAML file a composition reads: ours and Hydra's packaged configs (its hydra/ groups)
YAML_FILES = sorted(CONF_DIR.rglob("*.yaml")) + sorted((Path(hydra.__file__).parent / "conf").rglob("*.yaml"))
#: scalars where YAML 1.1's rules, YAML 1.2's floats (OmegaConf's resolver) and strings part ways
SCALARS = "a: 1e-5\nb: .inf\nc: 1_000\nd: yes\ne: ~\nf: 2026-01-01\ng: 0x1F\nh: -.5e3\ni: 1:30\nj: '1e3'\nk: .NaN\n"


def loaded(text: str, loader: type) -> str:
    """``text`` as ``loader`` reads it, spelled with the types (1 and 1.0 and True differ)."""
    return repr(yaml.load(text, Loader=loader))


def test_the_libyaml_loader_reads_every_config_as_omegaconfs_loader_does():
    assert len(YAML_FILES) > 40 and yaml.__with_libyaml__
    for path in YAML_FILES:
        text = path.read_text()
        assert loaded(text, libyaml_loader()) == loaded(text, OMEGACONF_LOADER()), path
    assert loaded(SCALARS, libyaml_loader()) == loaded(SCALARS, OMEGACONF_LOADER())
    assert yaml.load(SCALARS, Loader=libyaml_loader())["a"] == 1e-5  # OmegaConf's float, not YAML 1.1's string


@pytest.mark.parametrize(
    "text", ["a: 1\na: 2\n", "a: [1, 2\n", "a: b: c\n", "a:\n  - 1\n - 2\n", "a: 1\n\tb: 2\n", "- a\nb: 1\n"]
)
def test_the_libyaml_loader_fails_where_omegaconfs_loader_does(text):
    """The same kind of error at the same line and column (libyaml words some problems its own way); a duplicate
    key is OmegaConf's own error, word for word."""
    errors = []
    for loader in (libyaml_loader(), OMEGACONF_LOADER()):
        stream = io.StringIO(text)
        stream.name = "mine.yaml"
        with pytest.raises(yaml.MarkedYAMLError) as err:
            yaml.load(stream, Loader=loader)
        mark = err.value.problem_mark
        errors.append((type(err.value), mark.name, mark.line, mark.column))
    assert errors[0] == errors[1]
    if errors[0][0] is yaml.constructor.ConstructorError:
        assert "found duplicate key a" in str(err.value)


def test_omegaconf_and_hydra_read_yaml_with_the_libyaml_loader(tmp_path):
    assert omegaconf._utils.get_yaml_loader is libyaml_loader  # vafts_cosim.config.compose.register put it there
    (tmp_path / "twice.yaml").write_text("k: 1\nk: 2\n")
    with pytest.raises(yaml.constructor.ConstructorError, match="found duplicate key k"):
        OmegaConf.load(tmp_path / "twice.yaml")
