"""Grounding settings as one object: built once, validated, written to report.json, compared on --resume."""

import json

import pytest

from cabto.errors import CabtoError
from cabto.grounding.loop import GroundingConfig
from cabto.grounding.pipeline import ground_taskset
from cabto.grounding.settings import GroundingSettings
from cabto.io.taskset import resolve_taskset_path

COVER = str(resolve_taskset_path("cover"))
SYMBOLIC = dict(simulator="symbolic", policy_types=["domain-action"])


def test_a_loop_config_and_fields_make_one_settings_object_whose_loop_part_round_trips():
    st = GroundingSettings.make(GroundingConfig(seed=4, max_fc=1), jobs=2, n_starts=3)
    assert (st.seed, st.max_fc, st.n_starts, st.jobs) == (4, 1, 3, 2)
    assert st.loop_config() == GroundingConfig(seed=4, max_fc=1, n_starts=3)
    assert st.lm_options_for_backend() == {"seed": 4}  # the offline backend gets the run's seed


@pytest.mark.parametrize("field, value, words", [
    ("jobs", 0, "greater than or equal to 1"),
    ("executor", "threads", "'auto', 'in-process', 'pool' or 'ray'"),
    ("min_rate", 1.5, "less than or equal to 1"),
    ("colour", "red", "Extra inputs are not permitted"),
])
def test_a_bad_setting_is_one_error_naming_the_field(field, value, words):
    with pytest.raises(CabtoError) as e:
        GroundingSettings.make(**{field: value})
    assert e.value.field == field and words in str(e.value) and repr(value) in str(e.value)


def test_report_json_holds_every_setting(tmp_path):
    st = GroundingSettings.make(simulator_options={"max_states": 5000}, retries=1, **SYMBOLIC)
    run = ground_taskset(COVER, tmp_path, st)
    got = json.loads((tmp_path / "report.json").read_text())["settings"]
    assert got == run.report["settings"]
    assert got["policy_types"] == ["domain-action"] and got["retries"] == 1 and got["executor"] == "auto"
    assert got["simulator_options"] == {"max_states": 5000} and got["seed"] == 0
    assert set(GroundingSettings.model_fields) <= set(got)


def test_option_values_that_may_be_credentials_are_never_reported():
    st = GroundingSettings.make(lm="openai/gpt-4o", lm_options={"api_key": "s3cr3t", "temperature": 0.2},
                                policy_options={"vla": {"hf_token": "t0ken", "max_actions": 9}})
    got = st.report(["scripted"])
    assert got["lm_options"] == {"api_key": "<redacted>", "temperature": 0.2}
    assert got["policy_options"] == {"vla": {"hf_token": "<redacted>", "max_actions": 9}}
    assert "s3cr3t" not in json.dumps(got) and "t0ken" not in json.dumps(got)


def test_resume_continues_under_another_executor_and_refuses_another_loop_setting(tmp_path):
    first = ground_taskset(COVER, tmp_path, **SYMBOLIC)
    again = ground_taskset(COVER, tmp_path, resume=True, jobs=2, executor="pool", **SYMBOLIC)
    assert again.report["metrics"] == first.report["metrics"]
    assert again.report["simulator"]["replayed_from_journal"] > 0
    with pytest.raises(CabtoError, match="different run"):
        ground_taskset(COVER, tmp_path, resume=True, n_starts=2, **SYMBOLIC)


def test_settings_or_fields_not_both(tmp_path):
    with pytest.raises(TypeError, match="not both"):
        ground_taskset(COVER, tmp_path, GroundingSettings(), jobs=2)
