"""The litellm backend over a real HTTP connection: litellm's own client against an OpenAI-compatible
server on loopback (tests/openai_server.py). What the server receives, what the run does with its
replies, retries with backoff, timeouts, broken bodies, the cache, and the key kept out of every file."""

import json
import secrets
from pathlib import Path

import pytest

from cabto.errors import CabtoError
from cabto.io.pddl import load_domain
from cabto.io.taskset import load_taskset, resolve_taskset_path
from cabto.lm.llm import LiteLLMBackend
from cabto.plugins import PluginRegistry
from cabto.plugins.interfaces import ProposalRequest
from openai_server import ChatServer
from test_llm import COVER, COVER_READING, PICK_P, PICK_S, PLACE_P, reply

MODEL = "openai/some-model"
DEFECTIVE_PICK_P = dict(PICK_P, add=["IsHolding(?x)"])  # the place it leaves is not said to be empty


def _last_user(body: dict) -> str:
    users = [m for m in body["messages"] if m["role"] == "user"]
    c = users[-1]["content"]
    return c if isinstance(c, str) else "\n".join(p.get("text", "") for p in c if isinstance(p, dict))


def _first_user(body: dict) -> str:
    return next(m["content"] for m in body["messages"] if m["role"] == "user")


def _job(text: str) -> str:
    text = " ".join(text.split())
    for marker, job in (("Your reply could not be used", "repair"), ("could not reach these goals", "feedback"),
                        ("was not realized by its policy", "params"), ("No control policy made", "refine"),
                        ("# Scene reading of task set:", "read"), ("# Task set:", "propose")):
        if marker in text:
            return job
    raise AssertionError(f"a request the test does not expect: {text[:200]}")


class Model:
    """A scripted model: a flawed proposal, a complete one on planning feedback, hyperparameters on
    execution feedback, and a refinement whose first reply has a proposal's shape."""

    def __init__(self):
        self.jobs: list[str] = []

    def __call__(self, body: dict) -> str:
        job = _job(_last_user(body))
        self.jobs.append(job)
        if job == "repair":
            assert _job(_first_user(body)) == "refine", "only the refinement gets a reply of the wrong shape"
            return json.dumps({"action": PICK_P, "why": "the place becomes empty"})
        return {
            "read": COVER_READING,
            "propose": reply([PICK_S, DEFECTIVE_PICK_P]),
            "feedback": reply([PICK_S, DEFECTIVE_PICK_P, PLACE_P]),
            "params": json.dumps({"params": {"approach": 0.12}, "why": "higher"}),
            "refine": reply([PICK_P]),  # {"actions": [...]}: not a refinement's shape
        }[job]


def _files_text(*dirs: Path) -> str:
    return "".join(p.read_bytes().decode("latin-1") for d in dirs for p in Path(d).rglob("*") if p.is_file())


def test_cabto_ground_through_an_openai_compatible_server_end_to_end(cli, tmp_path, monkeypatch):
    key = "sk-test-" + secrets.token_hex(16)
    monkeypatch.setenv("OPENAI_API_KEY", key)
    cache = tmp_path / "cache"
    monkeypatch.setenv("CABTO_LM_CACHE", str(cache))
    model = Model()
    with ChatServer(model) as server:
        args = ("ground", "cover", "--lm", MODEL, "--lm-base-url", server.base_url, "--lm-option", "backoff=0",
                "-q")
        code, out, err = cli(*args, "--out", tmp_path / "run")
        assert code == 0, err
        rep = json.loads((tmp_path / "run" / "report.json").read_text())
        assert rep["metrics"]["csr"] == 1.0 and rep["metrics"]["asr"] == 1.0
        assert model.jobs[:3] == ["read", "propose", "feedback"]
        assert model.jobs.count("params") == 2 and model.jobs[-2:] == ["refine", "repair"]
        # What went over the wire.
        bodies = server.bodies()
        assert len(bodies) == rep["lm"]["usage"]["calls"] == len(model.jobs)
        assert all(r["path"] == "/v1/chat/completions" for r in server.requests)
        for b in bodies:
            assert b["model"] == "some-model" and b["response_format"] == {"type": "json_object"}
            assert b["temperature"] == 0.0 and b["seed"] == 0
            assert b["messages"][0]["role"] == "system"
        assert all({k.lower(): v for k, v in r["headers"].items()}["authorization"] == f"Bearer {key}"
                   for r in server.requests)
        by_job = dict(zip(model.jobs, bodies))
        assert "a small red cube" in _first_user(by_job["propose"])  # the task set
        assert "unsupported atoms" in _last_user(by_job["feedback"])  # the planning contexts
        assert "+IsEmpty(" in _last_user(by_job["params"])  # the execution context: what else changed
        refine = _last_user(by_job["refine"])
        assert "+IsEmpty(" in refine and "PickFromPlace" in refine
        assert "the reply has no 'action'" in _last_user(by_job["repair"])
        # The wrong-shaped reply was counted, answered and repaired; the refined model holds.
        st = rep["lm"]["stats"]
        assert st["invalid_replies"] == 1 and st["unusable_replies"] == 0
        assert st["invalid"][0]["job"] == "refinement"
        assert rep["refinements"] and rep["refinements"][0]["why"] == "add +IsEmpty(?p)"
        exported = {a.name.lower(): a for a in load_domain(tmp_path / "run" / "domain.pddl").schemas}
        assert "isempty(?p)" in {str(a).lower() for a in exported["pickfromplace"].add}
        assert not server.errors
        # The key went to the server only: not to the outputs, the journal or the cache.
        assert key not in _files_text(tmp_path / "run", cache) and key not in out + err
        # A second run answers every request from the cache: the server hears nothing. The reply of
        # the wrong shape was never stored; the refinement's request gets the repaired answer at once.
        n = len(server.requests)
        code, _, err = cli(*args, "--out", tmp_path / "again")
        assert code == 0, err
        assert len(server.requests) == n
        again = json.loads((tmp_path / "again" / "report.json").read_text())
        assert again["lm"]["stats"]["cache_hits"] == n - 1 and again["lm"]["usage"]["calls"] == 0
        assert again["lm"]["stats"]["invalid_replies"] == 0
        assert (tmp_path / "again" / "domain.pddl").read_bytes() == (tmp_path / "run" / "domain.pddl").read_bytes()


@pytest.fixture(scope="module")
def cover():
    ts = load_taskset(resolve_taskset_path("cover"))
    return ts, tuple(PluginRegistry(entry_points=False).create("policy", "scripted").skills(ts))


def test_429_and_500_are_retried_with_growing_backoff(cover, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test-retries")
    ts, skills = cover
    with ChatServer([{"status": 429}, {"status": 500}, reply(COVER)]) as server:
        lm = LiteLLMBackend(MODEL, base_url=server.base_url, cache="off", backoff=0.2)
        assert len(lm.propose_models(ProposalRequest(ts, skills))) == 3
    t = [r["time"] for r in server.requests]
    assert len(t) == 3 and lm.stats()["retries"] == 2 and lm.usage().calls == 1
    assert t[1] - t[0] >= 0.2 and t[2] - t[1] >= 0.4  # backoff * 2**attempt, nothing retried unseen


def test_retries_run_out_with_one_clear_error(cover, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test-retries")
    ts, skills = cover
    with ChatServer([{"status": 500}, {"status": 500}]) as server:
        lm = LiteLLMBackend(MODEL, base_url=server.base_url, cache="off", backoff=0, retries=1)
        with pytest.raises(CabtoError) as e:
            lm.propose_models(ProposalRequest(ts, skills))
    assert len(server.requests) == 2
    assert f"{MODEL} at {server.base_url}: InternalServerError after 2 attempts" in str(e.value)


def test_a_server_slower_than_the_timeout_is_reported_clearly(cover, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test-timeout")
    ts, skills = cover
    with ChatServer([{"delay": 2, "content": reply(COVER)}, {"delay": 2, "content": reply(COVER)}]) as server:
        lm = LiteLLMBackend(MODEL, base_url=server.base_url, cache="off", backoff=0, retries=1, timeout=0.3)
        with pytest.raises(CabtoError) as e:
            lm.propose_models(ProposalRequest(ts, skills))
    assert len(server.requests) == 2
    assert str(e.value).endswith(f"{MODEL} at {server.base_url} did not answer within 0.3 s after 2 attempts; "
                                 "a slow server needs a longer limit: --lm-option timeout=SECONDS")


def test_a_broken_body_and_a_refused_request_are_reported_not_retried_forever(cover, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test-broken")
    ts, skills = cover
    with ChatServer([{"broken": True}]) as server:
        lm = LiteLLMBackend(MODEL, base_url=server.base_url, cache="off", backoff=0, retries=0)
        with pytest.raises(CabtoError, match="the server's reply is not a chat completion"):
            lm.propose_models(ProposalRequest(ts, skills))
    with ChatServer([{"status": 400}, reply(COVER)]) as server:
        lm = LiteLLMBackend(MODEL, base_url=server.base_url, cache="off", backoff=0)
        with pytest.raises(CabtoError, match="BadRequestError"):
            lm.propose_models(ProposalRequest(ts, skills))
    assert len(server.requests) == 1  # a bad request is not retried


@pytest.mark.parametrize("fault", [{"no_choices": True}, {"content": None}, {"content": "  "}],
                         ids=["no-choices", "null-content", "blank-content"])
def test_a_completion_without_a_reply_is_retried_then_reported(fault, cover, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test-empty")
    ts, skills = cover
    with ChatServer([fault, reply(COVER)]) as server:
        lm = LiteLLMBackend(MODEL, base_url=server.base_url, cache="off", backoff=0)
        assert len(lm.propose_models(ProposalRequest(ts, skills))) == 3
    assert len(server.requests) == 2 and lm.stats()["retries"] == 1
    with ChatServer([fault, fault]) as server:
        lm = LiteLLMBackend(MODEL, base_url=server.base_url, cache="off", backoff=0, retries=1)
        with pytest.raises(CabtoError) as e:
            lm.propose_models(ProposalRequest(ts, skills))
    assert len(server.requests) == 2
    assert f"{MODEL} at {server.base_url}: the reply has no" in str(e.value) and "after 2 attempts" in str(e.value)


def test_a_reply_cut_off_at_max_tokens_is_asked_once_more_then_parsed(cover, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test-cut")
    ts, skills = cover
    whole = reply(COVER)
    with ChatServer([{"finish": "length", "content": whole[:40]}, {"finish": "length", "content": whole[:40]},
                     whole]) as server:
        lm = LiteLLMBackend(MODEL, base_url=server.base_url, cache="off", backoff=0)
        assert len(lm.propose_models(ProposalRequest(ts, skills))) == 3
    # asked again once; the second cut reply went to the parser, whose repair request got the whole one
    assert len(server.requests) == 3 and lm.stats()["retries"] == 1 and lm.stats()["repairs"] == 1


@pytest.mark.parametrize("job", ["proposal", "policy parameters", "policy program", "refinement"])
def test_a_reply_without_the_jobs_key_is_invalid_and_after_the_repairs_unusable(job, cover, monkeypatch):
    from cabto.io.pddl import bind_to_taskset
    from cabto.io.taskset import reference_domain_path
    from cabto.plugins.interfaces import ExecutionContext, PolicyRequest, RefinementRequest
    from cabto.policies.keypoint import KeypointPolicyType

    monkeypatch.setenv("OPENAI_API_KEY", "sk-test-shapes")
    ts, skills = cover
    model = {s.name: s for s in bind_to_taskset(load_domain(reference_domain_path("cover")), ts).schemas}
    sk = {s.name: s for s in skills}
    program_skill = {s.name: s for s in KeypointPolicyType().skills(ts)}["pick"]
    wrong = {"proposal": {"action": PICK_P}, "policy parameters": {"program": "home()"},
             "policy program": {"params": {"approach": 0.1}}, "refinement": {"actions": [PICK_P]}}[job]
    with ChatServer([json.dumps(wrong)] * 3) as server:
        lm = LiteLLMBackend(MODEL, base_url=server.base_url, cache="off", backoff=0, max_repairs=2)
        feedback = (ExecutionContext(action="PickFromPlace", model={}, policy={}, n_starts=1),)
        got = {
            "proposal": lambda: lm.propose_models(ProposalRequest(ts, skills)),
            "policy parameters": lambda: lm.sample_policy(PolicyRequest(ts, model["PickFromPlace"], sk["pick"],
                                                                        "scripted", feedback)),
            "policy program": lambda: lm.sample_policy(PolicyRequest(ts, model["PickFromPlace"], program_skill,
                                                                     "keypoint")),
            "refinement": lambda: lm.refine_model(RefinementRequest(ts, model["PickFromPlace"],
                                                                    tuple(model.values()), (), {}, sk["pick"])),
        }[job]()
    assert got in (None, [])  # nothing usable came back ...
    st = lm.stats()
    assert len(server.requests) == 3 and st["invalid_replies"] == 3 and st["repairs"] == 2
    assert st["unusable_replies"] == 1 and st["unusable"][0]["job"] == job  # ... and that is counted apart
    assert all("the reply has no" in i["errors"][0] for i in st["invalid"])
