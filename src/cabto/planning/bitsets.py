"""Bitsets for BT Expansion's search: atoms as bit positions, sets of atoms as ints, an index of the
explored conditions for subset queries, the actions by the atoms they add and delete, and h²
mutexes. (Moved out of :mod:`cabto.planning.expansion`, which re-exports them.)"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import Any

from cabto.core import Atom

class SubsetIndex:
    """Explored conditions, answering "is any stored set a subset of this one?" quickly.

    Small collections are scanned (two integer operations per set beat any
    index; measured: the trie pays off only past a couple of thousand sets,
    where it makes an expansion 1.1-6.9x faster on the IPC instances of
    benchmarks/bench_expansion.py); past ``SCAN`` sets they go into a set-trie over
    their bits in ascending order (Savnik, "Index data structure for fast
    subset and superset queries", 2013), whose query only follows the bits the
    query set has. Written by hand: no maintained Python library offers a
    subset query over int bitsets.
    """

    SCAN = 2048
    END = -1  # key marking "a stored set ends here"

    def __init__(self) -> None:
        self.sets: list[int] = []
        self.root: dict[int, Any] = {}  # a trie: bit -> child node, END -> True

    def add(self, m: int) -> None:
        self.sets.append(m)
        if len(self.sets) == self.SCAN:
            for x in self.sets:
                self._insert(x)
        elif len(self.sets) > self.SCAN:
            self._insert(m)

    def _insert(self, m: int) -> None:
        node = self.root
        for i in set_bits(m):
            node = node.setdefault(i, {})
        node[self.END] = True

    def has_subset_of(self, q: int) -> bool:
        if len(self.sets) < self.SCAN:
            for x in self.sets:
                if x & q == x:
                    return True
            return False
        bits = list(set_bits(q))
        # depth-first over the trie, following only the query's bits (ascending)
        stack = [(self.root, 0)]
        n = len(bits)
        end = self.END
        while stack:
            node, i = stack.pop()
            if end in node:
                return True
            for j in range(i, n):
                child = node.get(bits[j])
                if child is not None:
                    stack.append((child, j + 1))
        return False


def set_bits(m: int) -> Iterator[int]:
    """The positions of the set bits of ``m``, lowest first."""
    while m:
        low = m & -m
        yield low.bit_length() - 1
        m ^= low


def adders_index(add: list[int]) -> dict[int, list[int]]:
    """For each atom bit, the actions (indices into ``add``, the add masks) that add it."""
    adders: dict[int, list[int]] = {}
    for i, m in enumerate(add):
        while m:
            low = m & -m
            adders.setdefault(low, []).append(i)
            m ^= low
    return adders


def actions_by_atom(sets: list[frozenset[Atom]], bit: dict[Atom, int], n_atoms: int) -> list[int]:
    """For each atom (by its bit position, ``bit``), the actions whose set in ``sets`` (one set of
    atoms per action, e.g. their adds) holds it, as a bitset over action indices. Built as rows of
    bytes turned into ints once (or-ing bits into growing ints one at a time copies the int each time;
    measured: 1.5x faster than going through the actions' masks)."""
    rows = [bytearray((len(sets) + 7) >> 3) for _ in range(n_atoms)]
    for ai, atoms in enumerate(sets):
        byte, b = ai >> 3, 1 << (ai & 7)
        for atom in atoms:
            i = bit.get(atom)
            if i is not None:  # an atom outside the index (a delete never reachable) is in no condition
                rows[i][byte] |= b
    return [int.from_bytes(r, "little") for r in rows]


def candidates(c: int, adders: dict[int, list[int]]) -> list[int]:
    """The actions that add an atom of condition ``c``, in index order."""
    cand: set[int] = set()
    while c:
        low = c & -c
        cand.update(adders.get(low, ()))
        c ^= low
    return sorted(cand)


def h2_compatible(n_atoms: int, pre: list[int], add: list[int], dele: list[int], s0: int) -> list[int]:
    """For each atom, the atoms it can be true together with in some reachable state (h², Haslum &
    Geffner 2000): ``compat[q]`` has bit r set unless {q, r} is a mutex. An atom that is never
    reachable has ``compat[q] == 0``.

    Fixpoint over bitsets: an action whose precondition is reachable as a set of pairs makes its
    adds reachable with each other, and with every atom q it does not delete that is reachable
    together with all of its preconditions.
    """
    compat = [0] * n_atoms
    for i in set_bits(s0):
        compat[i] = s0
    reach = s0
    changed = True
    while changed:
        changed = False
        for pa, aa, da in zip(pre, add, dele):
            if pa & reach != pa or any(compat[i] & pa != pa for i in set_bits(pa)):
                continue  # some precondition, or pair of them, is not reachable yet
            # atoms that can hold alongside the whole precondition and survive the action
            keep = reach & ~da & ~aa
            for i in set_bits(pa):
                keep &= compat[i]
            for i in set_bits(aa):
                if compat[i] | aa | keep != compat[i]:
                    compat[i] |= aa | keep
                    changed = True
            for i in set_bits(keep):
                if compat[i] | aa != compat[i]:
                    compat[i] |= aa
                    changed = True
            if aa & ~reach:
                reach |= aa
                changed = True
    return compat


class AtomIndex:
    """Bit positions of atoms; masks of sets of atoms."""

    def __init__(self, atoms: tuple[Atom, ...]):
        self.atoms = atoms
        self.bit = {a: i for i, a in enumerate(atoms)}
        self.val = {a: 1 << i for i, a in enumerate(atoms)}

    def mask(self, atoms: Iterable[Atom]) -> int:
        # The atoms of a set are distinct, so the sum of their bits is their union; sum over map runs
        # in C (measured: 2-3x faster than or-ing in a Python loop, and masks are most of a small
        # problem's time).
        if not isinstance(atoms, (set, frozenset)):
            atoms = set(atoms)
        return sum(map(self.val.__getitem__, atoms))

    def unmask(self, m: int) -> frozenset[Atom]:
        out = []
        while m:
            low = m & -m
            out.append(self.atoms[low.bit_length() - 1])
            m ^= low
        return frozenset(out)
