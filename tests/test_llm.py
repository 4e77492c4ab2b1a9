"""The litellm backend, driven through litellm's own mock_response by recorded transcripts: prompt building,
reply parsing and validation, repairs, retries, the cache, and the three jobs inside the real grounding loop
(PyBullet checks included)."""

import json
import random

import pytest

from cabto.errors import CabtoError
from cabto.io.taskset import load_taskset, resolve_taskset_path
from cabto.lm.llm import LiteLLMBackend, scrub
from cabto.plugins import PluginRegistry
from cabto.plugins.interfaces import ProposalRequest, RefinementRequest

MODEL = "openai/gpt-4o-mini"


def act(name, skill, params, pre, add, dele, call=None):
    out = {"name": name, "skill": skill, "parameters": [{"name": n, "type": t} for n, t in params],
           "pre": pre, "add": add, "del": dele}
    if call is not None:
        out["call"] = call
    return out


PICK_S = act("PickFromSurface", "pick", [("?x", "item"), ("?s", "surface")], ["IsHandEmpty()", "On(?x, ?s)"],
             ["IsHolding(?x)"], ["IsHandEmpty()", "On(?x, ?s)"])
PICK_P = act("PickFromPlace", "pick", [("?x", "item"), ("?p", "place")], ["IsHandEmpty()", "On(?x, ?p)"],
             ["IsHolding(?x)", "IsEmpty(?p)"], ["IsHandEmpty()", "On(?x, ?p)"])
PLACE_P = act("PlaceOnPlace", "place", [("?x", "item"), ("?p", "place")], ["IsHolding(?x)", "IsEmpty(?p)"],
              ["On(?x, ?p)", "IsHandEmpty()"], ["IsHolding(?x)", "IsEmpty(?p)"])
COVER = [PICK_S, PICK_P, PLACE_P]


#: A correct reading of Cover (the model's first job in a grounding): it agrees with the offline reader.
COVER_READING = json.dumps({
    "objects": {**{n: {"kind": "item", "size": "small", "reason": "a small cube"} for n in "abc"},
                **{f"place_{n}": {"kind": "place", "reason": "a marked square"} for n in "abc"},
                "table": {"kind": "surface", "reason": "the table"}},
    "predicates": {"IsHandEmpty": {"role": "handempty", "reason": "the gripper holds nothing"},
                   "IsHolding": {"role": "holding", "reason": "the gripper holds the item"},
                   "IsEmpty": {"role": "empty", "reason": "nothing stands on the place"},
                   "On": {"role": "on", "arguments": ["thing", "support"], "reason": "the item rests on it"}}})


def reply(actions):
    return json.dumps({"actions": actions})


def transcript(tmp_path, *entries, name="t.jsonl"):
    path = tmp_path / name
    path.write_text("".join(json.dumps(e) + "\n" for e in entries))
    return str(path)


@pytest.fixture(scope="module")
def cover():
    ts = load_taskset(resolve_taskset_path("cover"))
    skills = tuple(PluginRegistry(entry_points=False).create("policy", "scripted").skills(ts))
    return ts, skills


def backend(tmp_path, *entries, **options):
    options.setdefault("cache", str(tmp_path / "cache"))
    return LiteLLMBackend(MODEL, transcript=transcript(tmp_path, *entries), backoff=0, **options)


def test_malformed_and_unknown_predicate_replies_are_answered_with_the_errors(tmp_path, cover):
    ts, skills = cover
    bad = dict(PICK_S, pre=["HandEmpty()", "On(?x, ?s)"])
    wrong_arity = dict(PLACE_P, add=["On(?x)", "IsHandEmpty()"])
    lm = backend(tmp_path, "I think the models are: {actions: [", reply([bad, PICK_P, wrong_arity]),
                 "Here you are:\n```json\n" + reply(COVER) + "\n```")
    models = lm.propose_models(ProposalRequest(ts, skills))
    assert [m.name for m in models] == ["PickFromSurface", "PickFromPlace", "PlaceOnPlace"]
    assert models[0].description == "skill: pick"
    st = lm.stats()
    assert st["invalid_replies"] == 2 and st["repairs"] == 2
    sent = [m["content"] for m in lm.last_messages if m["role"] == "user"]
    assert "not valid JSON" in sent[1]
    assert "undeclared predicate 'HandEmpty'" in sent[2] and "On(?x)" in sent[2]
    # The first prompt carries the task set and the skill catalogue.
    assert "a small red cube" in sent[0] and "- pick(x - item, s - location)" in sent[0]
    assert "IsEmpty(place)" in sent[0] and "hard: On(a, place_c)" in sent[0]


def test_after_the_repairs_the_usable_part_of_a_reply_is_kept(tmp_path, cover):
    ts, skills = cover
    bad = dict(PICK_S, skill="teleport")
    lm = backend(tmp_path, reply([bad, PICK_P]), reply([bad, PICK_P]), max_repairs=1)
    models = lm.propose_models(ProposalRequest(ts, skills))
    assert [m.name for m in models] == ["PickFromPlace"]
    assert "unknown skill 'teleport'" in lm.stats()["invalid"][0]["errors"][0]


def test_rate_limits_and_timeouts_are_retried_then_reported(tmp_path, cover):
    ts, skills = cover
    lm = backend(tmp_path, {"error": "rate_limit"}, {"error": "timeout"}, reply(COVER))
    assert len(lm.propose_models(ProposalRequest(ts, skills))) == 3
    assert lm.stats()["retries"] == 2 and lm.usage().calls == 1
    lm = backend(tmp_path, {"error": "rate_limit"}, {"error": "rate_limit"}, retries=1, cache="off")
    with pytest.raises(CabtoError, match="RateLimitError after 2 attempts"):
        lm.propose_models(ProposalRequest(ts, skills))


def test_transcript_errors_are_clear(tmp_path, cover):
    ts, skills = cover
    lm = backend(tmp_path, reply(COVER), cache="off")
    lm.propose_models(ProposalRequest(ts, skills))
    with pytest.raises(CabtoError, match="no reply left"):
        lm.propose_models(ProposalRequest(ts, skills))
    bad = tmp_path / "bad.jsonl"
    bad.write_text(json.dumps("ok") + "\n{not json\n")
    with pytest.raises(CabtoError, match=r"bad.jsonl: line 2: not JSON"):
        LiteLLMBackend(MODEL, transcript=str(bad))
    with pytest.raises(CabtoError, match="unknown option"):
        LiteLLMBackend(MODEL, temprature=0.3)


def test_the_cache_makes_a_rerun_offline_and_cache_only_fails_fast(tmp_path, cover):
    ts, skills = cover
    first = backend(tmp_path, reply(COVER))
    models = first.propose_models(ProposalRequest(ts, skills))
    assert first.usage().calls == 1 and first.usage().prompt_tokens > 0
    again = LiteLLMBackend(MODEL, cache=str(tmp_path / "cache"), cache_only=True)
    assert again.propose_models(ProposalRequest(ts, skills)) == models
    assert again.usage().calls == 0 and again.stats()["cache_hits"] == 1
    other = LiteLLMBackend(MODEL, cache=str(tmp_path / "cache"), cache_only=True, temperature=0.7)
    with pytest.raises(CabtoError, match="no cached reply for this proposal request"):
        other.propose_models(ProposalRequest(ts, skills))


def test_keys_come_from_the_environment_only_and_never_reach_cache_or_errors(tmp_path, cover, monkeypatch):
    ts, skills = cover
    key = "sk-live-0123456789abcdefghij"
    monkeypatch.setenv("OPENAI_API_KEY", key)
    with pytest.raises(CabtoError, match="environment only"):
        LiteLLMBackend(MODEL, api_key=key)
    lm = backend(tmp_path, reply(COVER))
    lm.propose_models(ProposalRequest(ts, skills))
    for f in (tmp_path / "cache").rglob("*"):
        if f.is_file():
            assert key.encode() not in f.read_bytes()
    assert key not in json.dumps(lm.stats()) and key not in scrub(f"bad key {key}")
    lm = backend(tmp_path, {"error": "auth"}, cache="off")
    with pytest.raises(CabtoError, match="set the provider's API key in the environment") as e:
        lm.propose_models(ProposalRequest(ts, skills))
    assert key not in str(e.value)


def test_cli_grounds_with_planning_feedback_and_reports_tokens_and_cost(tmp_path, cli):
    """--lm MODEL through the real loop: the first proposal cannot reach the goals (nothing puts an item
    on a place), the planning contexts go back, the revised set is complete; a rerun from the cache
    alone reproduces the domain with no call."""
    t = transcript(tmp_path, COVER_READING, reply([PICK_S, PICK_P]), reply(COVER))
    code, out, err = cli("ground", "cover", "--lm", MODEL, "--lm-option", f"transcript={t}", "--lm-option",
                         f"cache={tmp_path / 'cache'}", "--out", tmp_path / "run", "-q")
    assert code == 0, err
    rep = json.loads((tmp_path / "run" / "report.json").read_text())
    assert rep["metrics"]["csr"] == 1.0 and rep["metrics"]["fc"] == 1
    u = rep["lm"]["usage"]
    assert u["calls"] == 3 and u["prompt_tokens"] > 0 and u["completion_tokens"] > 0 and u["cost_usd"] > 0
    assert rep["lm"]["stats"]["model"] == MODEL
    assert rep["reading"]["taken"] == [] and {r["used"] for r in rep["reading"]["rows"]} == {"both"}
    assert "prompt +" in (tmp_path / "run" / "report.md").read_text()
    code, out, err = cli("ground", "cover", "--lm", MODEL, "--lm-cache-only", "--lm-option",
                         f"cache={tmp_path / 'cache'}", "--out", tmp_path / "again", "-q")
    assert code == 0, err
    assert "3 LM answer(s) came from the cache (0 request(s) went out)" in err
    assert (tmp_path / "again" / "domain.pddl").read_text() == (tmp_path / "run" / "domain.pddl").read_text()
    assert json.loads((tmp_path / "again" / "report.json").read_text())["lm"]["usage"]["calls"] == 0
    code, out, err = cli("ground", "cover", "--lm", "nonsense", "--out", tmp_path / "x")
    assert code == 1 and "litellm model string" in err


def test_planning_feedback_prompt_carries_the_unsupported_atoms(tmp_path, cover):
    from cabto.grounding.loop import GroundingConfig, plan_goals

    ts, skills = cover
    lm = backend(tmp_path, reply([PICK_S, PICK_P]), reply(COVER))
    first = lm.propose_models(ProposalRequest(ts, skills))
    plans = plan_goals(ts, first, GroundingConfig())
    failing = {g: r.context for g, r in plans.items() if not r.solved}
    assert len(lm.propose_models(ProposalRequest(ts, skills, failing, tuple(first)))) == 3
    fb = lm.last_messages[-1]["content"]
    assert "unsupported atoms" in fb and "On(a, place_a)" in fb and "### goal easy" in fb
    assert lm.last_messages[2]["role"] == "assistant"  # the same conversation


@pytest.mark.slow
def test_policy_sampling_and_refinement_through_the_lm(tmp_path):
    """A defective model (PickFromPlace without its IsEmpty add): the first attempt runs the skill's
    defaults, the next two ask the LM for hyperparameters (one reply names an unknown one and is repaired),
    then cross-level refinement asks the LM for a corrected model, which the simulator confirms."""
    from cabto.grounding.loop import GroundingConfig
    from cabto.grounding.pipeline import ground_taskset

    defective = dict(PICK_P, add=["IsHolding(?x)"])
    t = transcript(tmp_path, COVER_READING, reply([PICK_S, defective, PLACE_P]),
                   json.dumps({"params": {"gripper_force": 3}}),
                   json.dumps({"params": {"approach": 0.12, "lift": 0.15}, "why": "higher"}),
                   json.dumps({"params": {"approach": 0.08}}),
                   json.dumps({"action": PICK_P, "why": "the place becomes empty"}))
    run = ground_taskset(resolve_taskset_path("cover"), tmp_path / "run", lm="litellm",
                         lm_options={"model": MODEL, "transcript": t, "cache": "off", "backoff": 0},
                         entry_points=False, config=GroundingConfig(n_max=3, max_fc=0))
    attempts = [a for a in run.result.attempts if a.model == "PickFromPlace"]
    assert [a.attempt for a in attempts] == [1, 2, 3, 1]
    assert dict(attempts[1].policy.params)["approach"] == 0.12 and dict(attempts[1].policy.params)["lift"] == 0.15
    assert dict(attempts[2].policy.params)["approach"] == 0.08
    assert not any(a.consistent for a in attempts[:3]) and attempts[3].consistent
    assert run.result.refinements[0].why == "add +IsEmpty(?p)"
    assert run.result.complete
    st = run.report["lm"]
    assert st["usage"]["calls"] == 6 and st["stats"]["invalid_replies"] == 1
    assert "unknown hyperparameter(s) gripper_force" in st["stats"]["invalid"][0]["errors"][0]


def test_the_lm_writes_keypoint_programs_and_the_sandbox_screens_them(tmp_path):
    from cabto.grounding.loop import GroundingConfig
    from cabto.grounding.pipeline import ground_taskset
    from cabto.policies.keypoint import KeypointPolicyType, program_for

    ts = load_taskset(resolve_taskset_path("cover"))
    sk = {s.name: s for s in KeypointPolicyType().skills(ts)}
    pick = program_for(sk["pick"], {"approach": 0.11})
    place = program_for(sk["place"], {"clearance": 0.004})
    t = transcript(tmp_path, COVER_READING, reply(COVER), json.dumps({"program": "import os\nos.system('ls')"}),
                   json.dumps({"program": pick}), json.dumps({"program": pick}), json.dumps({"program": place}))
    run = ground_taskset(resolve_taskset_path("cover"), tmp_path / "run", lm="litellm",
                         lm_options={"model": MODEL, "transcript": t, "cache": "off"}, policy_types=["keypoint"],
                         entry_points=False, config=GroundingConfig(max_fc=0))
    assert run.result.complete
    programs = {a.model.name: dict(a.policy.params)["program"] for a in run.result.system.actions}
    assert programs == {"PickFromSurface": pick, "PickFromPlace": pick, "PlaceOnPlace": place}
    st = run.report["lm"]["stats"]
    assert st["invalid_replies"] == 1 and "refused by the sandbox" in st["invalid"][0]["errors"][0]
    system = json.loads((tmp_path / "run" / "system.json").read_text())
    assert any("program" in json.dumps(a) for a in system["actions"])


def test_the_loop_drives_the_vla_stub_like_any_policy_type(tmp_path):
    from cabto.grounding.loop import GroundingConfig
    from cabto.grounding.pipeline import ground_taskset

    null = json.dumps({"action": None, "why": "cannot tell"})
    t = transcript(tmp_path, COVER_READING, reply(COVER), null, null, null)
    run = ground_taskset(resolve_taskset_path("cover"), tmp_path / "run", lm="litellm",
                         lm_options={"model": MODEL, "transcript": t, "cache": "off", "policies": "off"},
                         policy_types=["vla"], entry_points=False, config=GroundingConfig(n_max=1, max_fc=0))
    assert not run.result.system.actions and len(run.result.attempts) == 3
    for a in run.result.attempts:
        assert a.policy.type == "vla" and not a.consistent
        assert all("no VLA model is installed" in o.error for o in a.context.outcomes)
    assert run.result.refinement_cycles == 3


def test_vision_models_get_before_and_after_images(tmp_path, cover):
    from cabto.core.actions import ActionSchema
    from cabto.grounding.work import CheckUnit, WorkerSpec, Worker
    from cabto.lm.replies import ActionReply, to_schema

    ts, skills = cover
    assert LiteLLMBackend("openai/gpt-4o").wants_images and not LiteLLMBackend("ollama/llama3").wants_images
    sk = {s.name: s for s in skills}
    defective = to_schema(ActionReply.model_validate(dict(PICK_P, add=["IsHolding(?x)"])), ts, sk)
    world = Worker(WorkerSpec(str(resolve_taskset_path("cover"))))
    pt = world.policy_type("scripted")
    ctx = world.run(CheckUnit(defective, pt.sample(sk["pick"], random.Random(0)), 1, 0, images=True))
    world.close()
    assert ctx.outcomes[0].before_png and not ctx.consistent
    vis = LiteLLMBackend(MODEL, transcript=transcript(tmp_path, json.dumps({"action": PICK_P})), cache="off",
                         vision=True)
    refined = vis.refine_model(RefinementRequest(ts, defective, (defective,), (ctx,), {}, sk["pick"]))
    assert isinstance(refined, ActionSchema) and refined.add == to_schema(
        ActionReply.model_validate(PICK_P), ts, sk).add
    parts = vis.last_messages[-1]["content"]
    assert "changed without the model saying so: +IsEmpty(" in parts[0]["text"]
    images = [p["image_url"]["url"] for p in parts if p["type"] == "image_url"]
    assert len(images) == 2 and all(u.startswith("data:image/png;base64,iVBOR") for u in images)
    # Policy sampling after a failed attempt sees the same images.
    from cabto.plugins.interfaces import PolicyRequest

    vis = LiteLLMBackend(MODEL, transcript=transcript(tmp_path, json.dumps({"params": {"approach": 0.12}}),
                                                      name="p.jsonl"), cache="off", vision=True)
    pol = vis.sample_policy(PolicyRequest(ts, defective, sk["pick"], "scripted", (ctx,)))
    assert dict(pol.params)["approach"] == 0.12
    assert sum(p["type"] == "image_url" for p in vis.last_messages[-1]["content"]) == 2
    blind = LiteLLMBackend(MODEL, transcript=transcript(tmp_path, json.dumps({"params": {"approach": 0.12}}),
                                                        name="b.jsonl"), cache="off", vision=False)
    blind.sample_policy(PolicyRequest(ts, defective, sk["pick"], "scripted", (ctx,)))
    assert isinstance(blind.last_messages[-1]["content"], str)


def test_a_model_proposed_twice_under_two_names_is_checked_once(tmp_path):
    """The LM proposes Cover's pick from the table twice, under two names: the second is rejected as
    the same model as the first, is never checked in the simulator, and is in neither the system nor
    the exported domain."""
    from cabto.grounding.loop import GroundingConfig
    from cabto.grounding.pipeline import ground_taskset

    again = dict(PICK_S, name="PickFromTable")
    t = transcript(tmp_path, COVER_READING, reply([PICK_S, again, PICK_P, PLACE_P]))
    run = ground_taskset(resolve_taskset_path("cover"), tmp_path / "run", lm="litellm",
                         lm_options={"model": MODEL, "transcript": t, "cache": "off", "backoff": 0},
                         entry_points=False, config=GroundingConfig(max_fc=0))
    assert run.result.complete
    assert run.report["rejected"] == [{"model": "PickFromTable", "why": "the same model as PickFromSurface"}]
    assert {a.model for a in run.result.attempts} == {"PickFromSurface", "PickFromPlace", "PlaceOnPlace"}
    assert "PickFromTable" not in {a.model.name for a in run.result.system.actions}
    assert "pickfromtable" not in (tmp_path / "run" / "domain.pddl").read_text().lower()
