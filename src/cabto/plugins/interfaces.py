"""What a plugin implements: the interfaces of LM backends, policy types, simulators,
planners and exporters.

They are abstract base classes. A plugin's class may subclass them (then
Python itself refuses to instantiate it while an abstract method is missing)
or merely provide the same methods; the registry checks either way and names
the plugin and the missing methods when one is absent.

The grounding loop, the planners and the CLI see simulators, LM backends and
policy types only through these interfaces, so a built-in and a third-party
plugin are indistinguishable.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any
from collections.abc import Iterable, Iterator, Mapping, Sequence

from cabto.core.actions import ActionSchema
from cabto.core.atoms import Atom
from cabto.core.system import PolicyRef
from cabto.core.types import Parameter
from cabto.plugins.contexts import ExecutionContext, StartOutcome  # noqa: F401  (part of the contract)

if TYPE_CHECKING:  # pragma: no cover - typing only
    import random

    from cabto.bt.nodes import Node
    from cabto.core.tasks import Domain, Task, TaskSet
    from cabto.errors import InputError
    from cabto.planning.expansion import PlanningContext
    from cabto.plugins.robot import Robot


# -- skills and policies --------------------------------------------------------

@dataclass(frozen=True)
class HyperParameter:
    """One tunable number of a skill, with the range a policy sampler may search."""

    name: str
    default: float
    low: float | None = None
    high: float | None = None
    doc: str = ""


@dataclass(frozen=True)
class Skill:
    """A parameterised skill of a policy type: what a model proposer reads.

    ``intent`` is one line saying what the skill is for ("pick up ?obj from
    ?place with ?arm"); ``parameters`` are typed with the task set's types.
    ``objects``: per parameter, the objects the policy can act on there, as the scene shows them
    (a pick's ``?x`` the graspable things, never a table or an arm); empty, or an empty tuple for a
    parameter: any object of its type. Proposers explore no typing that these rule out.
    ``reach``: for each arm that works only at some surfaces (its own table on a two-arm platform),
    the arm and those surfaces; an arm not listed works everywhere. Proposers try the skill on what
    stands there (the policy fails elsewhere).
    ``needs``: lifted atoms over the parameters (in the task set's own predicates; constants
    allowed) without which the policy refuses before it moves: the held ``?x`` and the ``?to``
    standing on ``?s`` of a pour. A hint for choosing starts to explore from, never a model:
    proposers still learn the preconditions from what the skill does.
    """

    name: str
    parameters: tuple[Parameter, ...]
    intent: str
    hyperparameters: tuple[HyperParameter, ...] = ()
    capabilities: frozenset[str] = frozenset()
    objects: tuple[tuple[str, ...], ...] = ()
    reach: tuple[tuple[str, tuple[str, ...]], ...] = ()
    needs: tuple[Atom, ...] = ()

    def defaults(self) -> tuple[tuple[str, Any], ...]:
        return tuple((h.name, h.default) for h in self.hyperparameters)


class PolicyFailure(Exception):
    """Raised by a policy that cannot go on (no IK solution, nothing grasped, step budget...).

    ``reason`` is a short sentence for the execution context.
    """

    def __init__(self, reason: str):
        super().__init__(reason)
        self.reason = reason


class UnrealizableState(Exception):
    """Raised by :meth:`Simulator.reset` for a state the scene cannot be put in."""

    def __init__(self, reason: str, atoms: Sequence[Atom] = ()):
        super().__init__(reason)
        self.reason = reason
        self.atoms = tuple(atoms)

    def init_error(self, simulator: str, file: str, hint: str = "") -> InputError:
        """The user's error when this is the task set's initial state: one line naming the atoms."""
        from cabto.errors import InputError

        atoms = ", ".join(map(str, self.atoms))
        return InputError(f"simulator {simulator!r} cannot realise the initial state: {self.reason}"
                          + (f" ({atoms})" if atoms else "") + (f"; {hint}" if hint else ""), file=file, field="init")


def check_state_vocabulary(taskset: TaskSet, state: Iterable[Atom]) -> None:
    """Raise :class:`UnrealizableState` for atoms of ``state`` that the task set cannot express
    (what every simulator's ``reset`` checks first)."""
    bad = taskset.vocabulary.invalid_atoms(state)
    if bad:
        raise UnrealizableState(f"atoms outside the task set's vocabulary ({bad[0][1]})", [a for a, _ in bad])


# -- simulators -----------------------------------------------------------------

class Simulator(ABC):
    """A world in which control policies run and atoms are observed.

    Life cycle: the factory makes an unloaded simulator; :meth:`load` builds
    the scene of a task set; then any number of ``reset`` → policy execution →
    ``observe`` rounds; :meth:`close` frees it. One simulator belongs to one
    process (PyBullet holds the GIL; parallelism means processes).
    """

    #: What the simulator offers policies, e.g. ``{"physics", "vision", "dual-arm"}``.
    capabilities: frozenset[str] = frozenset()
    #: Simulation steps per simulated second (``cabto run`` reports simulated time with it).
    steps_per_second: int = 240

    @abstractmethod
    def load(self, taskset: TaskSet, seed: int = 0) -> None:
        """Build the scene of ``taskset``, deterministically for ``seed``."""

    def fresh(self, render: bool = False) -> None:  # noqa: B027 (optional: a no-op where nothing lingers)
        """Start over from the scene :meth:`load` built, forgetting everything earlier work left
        behind, including state a ``reset`` does not restore. Called before every unit of
        grounding work, so that a unit's result depends on the unit alone; the unit resets before
        it observes or runs anything (so the scene need not be arranged in any state). ``render``: the
        unit takes images. The default does nothing, which is right for a simulator whose ``reset``
        restores all of its state."""

    @abstractmethod
    def observable_predicates(self) -> frozenset[str]:
        """The predicates :meth:`observe` can decide in this scene."""

    @abstractmethod
    def reset(self, state: frozenset[Atom]) -> None:
        """Arrange the world so that the atoms of ``state`` hold (and the other
        observable atoms, where the scene allows, do not). Raises
        :class:`UnrealizableState` naming the atoms that cannot be realized."""

    @abstractmethod
    def sample_state(self, required: frozenset[Atom], rng: random.Random) -> frozenset[Atom]:
        """A realizable state (a set of observable atoms) that includes ``required``,
        varied by ``rng``; raises :class:`UnrealizableState` if there is none."""

    @abstractmethod
    def observe(self) -> frozenset[Atom]:
        """Every observable atom that holds now."""

    @abstractmethod
    def render(self, width: int = 320, height: int = 240) -> bytes:
        """A PNG image of the scene from its fixed camera (``b""`` if it has none)."""

    @property
    @abstractmethod
    def steps(self) -> int:
        """Simulation steps taken since :meth:`load` (the shared step counter)."""

    @abstractmethod
    def close(self) -> None:
        """Free the simulator's resources; it may not be used afterwards."""

    def describe(self, taskset: TaskSet) -> dict[str, Any]:
        """What the simulator will build for ``taskset``, before anything runs (``cabto scene``):
        ``objects`` (name -> kind, evidence, confidence and, where known, position and size),
        ``arms`` (name -> the surfaces it reaches), ``predicates`` (name -> the role it is observed
        as, or ``static`` / ``unobservable``), ``reading`` (name -> the reader's decision, its
        evidence, confidence and the YAML line that declares it), ``support_first`` (the relations
        that name the support, container or thing held first, ``Supports(desk, book)``),
        ``questions`` (what the reader is unsure of, and the line that settles it), ``warnings``
        (what no model of the scene can tell apart). The default says what :mod:`cabto.scene` infers; a simulator adds its
        layout. Raises :class:`~cabto.errors.CabtoError` naming the object when the scene cannot
        be built."""
        from cabto.scene import Semantics, read, scene_warnings

        reading = read(taskset)
        roles = reading.roles
        kinds = reading.kinds
        sem = Semantics(taskset, {n: k.value for n, k in kinds.items()})
        in_goals = {a.predicate for _, g in taskset.goals for a in g}
        arity = {p.name: p.arity for p in taskset.predicates}

        def observed(name: str) -> str:
            if name in roles:
                return roles[name]
            if name in sem.negated:
                return f"not {sem.negated[name]}"
            return "static" if name in sem.static else "unobservable" if name in in_goals else "unknown"

        return {
            "taskset": taskset.name, "platform": taskset.platform.value,
            "objects": {n: {"kind": o.kind.value, "evidence": o.why, "confidence": f"read by {o.source}" if o.source else str(o.confidence),
                            **({"size_class": o.size} if o.size else {}),
                            "line": f"kind: {o.kind.value}"} for n, o in reading.objects.items()},
            "arms": {}, "predicates": {p: observed(p) for p in arity},
            "reading": {n: {"role": r.describe(arity[n]), "confidence": f"read by {r.source}" if r.source else str(r.confidence),
                            "evidence": list(r.evidence),
                            "line": r.yaml_line(arity[n])} for n, r in reading.predicates.items()},
            "support_first": sorted(reading.support_first),
            "questions": [{"about": q.about, "field": q.field, "inferred": q.inferred, "line": q.line,
                           "blocking": q.blocking} for q in reading.questions],
            "warnings": scene_warnings(taskset, kinds),
        }

    def jitter(self, rng: random.Random) -> bool:
        """Vary the layout a little (objects nudged) without changing any observed atom, so that a
        deployment starts from a seeded variant of the state; ``True`` if anything moved. The
        default moves nothing."""
        return False

    def robot(self) -> Robot | None:
        """The motion-and-perception API of the loaded scene (:class:`cabto.plugins.robot.Robot`),
        through which the scripted, keypoint and VLA policy types move the robot; ``None`` (the
        default) when the simulator offers none. A simulator that offers it lists the ``"robot"``
        capability."""
        return None


# -- policy types -----------------------------------------------------------------

class PolicyType(ABC):
    """A kind of control policy: its skill catalogue, a sampler, and execution."""

    #: Simulator capabilities the policies need (checked by :meth:`supports`).
    requires: frozenset[str] = frozenset()

    def supports(self, sim: Simulator) -> bool:
        """Whether the policies of this type can run in ``sim``."""
        return self.requires <= frozenset(getattr(sim, "capabilities", frozenset()))

    @abstractmethod
    def skills(self, taskset: TaskSet) -> list[Skill]:
        """The skill catalogue for ``taskset``: the skills a model proposer may use."""

    @abstractmethod
    def sample(self, skill: Skill, rng: random.Random,
               feedback: Sequence[Any] = ()) -> PolicyRef:
        """A policy for ``skill`` (hyperparameters drawn by ``rng``), given the
        execution contexts of earlier failed attempts in ``feedback``."""

    @abstractmethod
    def execute(self, sim: Simulator, policy: PolicyRef, args: tuple[str, ...],
                max_steps: int) -> Iterator[int]:
        """Run ``policy`` on the objects ``args`` in ``sim``. A generator: it yields
        the simulation steps each chunk took (so a BT runtime can tick between
        chunks), returns when the policy is done, and raises
        :class:`PolicyFailure` when it cannot go on or exceeds ``max_steps``."""


# -- exploration: running skills to learn from what they do ------------------------------

@dataclass(frozen=True)
class Probe:
    """A request to run one skill once in the simulator, for a proposer that learns from interaction.

    The start is drawn by the simulator's ``sample_state(required)`` with
    ``random.Random(seed)``, redrawn (a few times) while one of ``forbidden``
    holds. The policy is the skill's default policy of ``policy_type``.
    """

    policy_type: str
    skill: str
    args: tuple[str, ...]
    required: frozenset[Atom] = frozenset()
    forbidden: frozenset[Atom] = frozenset()
    seed: int = 0


@dataclass(frozen=True)
class Transition:
    """What a probe observed: the state before, the state after, and the policy's error.

    ``before`` is ``None`` when no start satisfying the probe could be realized; ``unrealized``
    then names the atoms the simulator could not make hold (what the report counts).
    """

    probe: Probe
    before: frozenset[Atom] | None
    after: frozenset[Atom] | None
    error: str | None = None
    unrealized: tuple[Atom, ...] = ()

    @property
    def succeeded(self) -> bool:
        return self.before is not None and self.error is None and self.after != self.before


# -- LM backends ----------------------------------------------------------------------

@dataclass(frozen=True)
class ProposalRequest:
    """What a model proposer is given (the paper's Eq. 3 inputs).

    ``feedback`` holds the planning contexts of the goals the previous
    proposal failed; ``explore`` (when the loop offers it) runs a batch of
    :class:`Probe` in the simulator and returns their :class:`Transition` in
    the same order, for proposers that learn models from interaction.
    """

    taskset: TaskSet
    skills: tuple[Skill, ...]
    feedback: Mapping[str, PlanningContext] = field(default_factory=dict)
    previous: tuple[ActionSchema, ...] = ()
    explore: Any = None
    #: For each skill, the policy type whose default policy a probe of it runs.
    policy_types: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class PolicyRequest:
    """What a policy sampler is given: a model, the skill to realize it, and contexts."""

    taskset: TaskSet
    model: ActionSchema
    skill: Skill
    policy_type: str
    feedback: tuple[Any, ...] = ()


@dataclass(frozen=True)
class RefinementRequest:
    """What cross-level refinement is given: a model no policy satisfied, and both contexts."""

    taskset: TaskSet
    model: ActionSchema
    models: tuple[ActionSchema, ...]
    execution: tuple[Any, ...] = ()
    planning: Mapping[str, PlanningContext] = field(default_factory=dict)
    skill: Skill | None = None
    explore: Any = None


@dataclass
class Usage:
    """What an LM backend spent: calls, tokens and dollars (0 offline)."""

    calls: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    cost_usd: float = 0.0


@dataclass(frozen=True)
class ReadingRequest:
    """Asks a backend for its reading of a task set (:meth:`LMBackend.read_taskset`):
    ``contradictions`` are what the atoms said against its previous reading, when it is asked again."""

    taskset: TaskSet
    contradictions: tuple[str, ...] = ()


class LMBackend(ABC):
    """A (language) model that proposes action models, samples policies and refines models."""

    #: ``True`` when every :meth:`propose_models` reply is the whole proposed model set (it then
    #: replaces the previous proposal); ``False`` when replies add to, or revise, what came before.
    complete_proposals: bool = False
    #: ``True`` when the backend reads images: the loop then asks the consistency checks for them
    #: (rendered before and after each start) and passes them in the execution contexts.
    wants_images: bool = False

    @abstractmethod
    def propose_models(self, request: ProposalRequest) -> list[ActionSchema]:
        """Lifted action models, each named after the skill that realizes it."""

    @abstractmethod
    def sample_policy(self, request: PolicyRequest) -> PolicyRef | None:
        """A policy for the model, or ``None`` to let the policy type sample one."""

    @abstractmethod
    def refine_model(self, request: RefinementRequest) -> ActionSchema | list[ActionSchema] | None:
        """A corrected model (it keeps the model's name), a list of specializations (each with its own
        name, e.g. one per object a parameter may take), or ``None`` when the backend has no better one."""

    def usage(self) -> Usage:
        """Calls, tokens and cost so far."""
        return Usage()

    #: Backends that read task sets define ``read_taskset(request: ReadingRequest)``, returning a
    #: :class:`cabto.scene.reading.second.ReadingProposal` (or ``None``: no usable reading). It is
    #: looked up, not declared here, so that a backend without it (the offline one) is never asked.


# -- planners and exporters -----------------------------------------------------------

@dataclass
class PlanOutcome:
    """What a planner returns for one task."""

    status: str  # "solved", "unsolvable", "limit reached", or a planner's own word
    tree: Node | None = None
    expanded: int | None = None
    context: PlanningContext | None = None
    method: str = ""  # how it was found, when a planner has several routes (``auto``)
    note: str = ""

    @property
    def solved(self) -> bool:
        return self.status == "solved"


class Planner(ABC):
    """A BT planner: a task in, a BT (or a reason there is none) out."""

    @abstractmethod
    def plan(self, domain: Domain, task: Task, *, time_limit: float | None = None,
             max_expanded: int | None = None, full_tree: bool = False) -> PlanOutcome:
        """Plan a BT that reaches ``task.goal`` from ``task.init``."""


class Exporter(ABC):
    """Writes a BT in some format."""

    #: File name suffix, with the dot (".xml").
    suffix: str = ""

    @abstractmethod
    def export(self, name: str, tree: Node, domain: Domain) -> str:
        """The text of ``tree`` (the BT of goal ``name``) in this format."""


#: The interface each kind's factory must produce.
INTERFACES: dict[str, type[ABC]] = {
    "lm": LMBackend,
    "policy": PolicyType,
    "simulator": Simulator,
    "planner": Planner,
    "exporter": Exporter,
}
