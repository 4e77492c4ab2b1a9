"""Articulated fixtures that pybullet_data lacks, generated as URDF at run time.

- A *chest*: an open box (five boxes: concave meshes cannot collide well) with
  a lid hinged at its back top edge (a revolute joint) and a handle bar on the
  lid's front edge. It stands for a cabinet, a fridge, an oven or a microwave:
  what matters for the task sets is a container whose door opens and closes.
  The lid opens upwards so that things are put in from above.
- A *drawer cabinet*: a carcass open at the front (five boxes) and a drawer, an open box on a
  prismatic joint along the front axis, with its front plate as tall as the carcass and a handle
  bar on the plate's top edge, standing off it like the lid's (so one grasp from above serves
  both). Things lie in the drawer and ride with it; it is put into from above when pulled out.
- A *button* on a prismatic joint held up by a weak position motor; the
  simulator latches it on/off each time it is pushed past 60% of its travel.
  Appliances carry one on a small control panel beside the chest; switches
  (a light, a radio) are a post with a button on top.

Frames: a fixture's local +x axis points at its front, where the robot stands.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from dataclasses import dataclass

WALL = 0.012
LID_T = 0.012
HANDLE = (0.012, 0.09, 0.012)  # half extents of the handle bar
HANDLE_RISE = 0.05  # the bar stands on two posts this far out from the lid's front edge
LID_MAX = 1.75  # rad
COUNTER = 0.0   # height of the counter a chest stands on
BUTTON_TRAVEL = 0.012
BUTTON_HALF = (0.02, 0.02, 0.008)


@dataclass(frozen=True)
class ChestGeometry:
    half: tuple[float, float, float]  # outer half extents of the box (without the lid)
    button: bool

    @property
    def inner(self) -> tuple[float, float, float]:
        hx, hy, hz = self.half
        return (hx - WALL, hy - WALL, hz - WALL / 2)


def _box(name_xyz, half, rgba) -> str:
    x, y, z = name_xyz
    hx, hy, hz = half
    geom = f'<geometry><box size="{2 * hx:.4f} {2 * hy:.4f} {2 * hz:.4f}"/></geometry>'
    origin = f'<origin xyz="{x:.4f} {y:.4f} {z:.4f}"/>'
    colour = f'<material name="m{abs(hash((x, y, z))) % 10**6}"><color rgba="{" ".join(map(str, rgba))}"/></material>'
    return (f"<visual>{origin}{geom}{colour}</visual>"
            f"<collision>{origin}{geom}</collision>")


def _inertial(mass: float, origin=(0.0, 0.0, 0.0), inertia: float = 0.001) -> str:
    x, y, z = origin
    return (f'<inertial><origin xyz="{x:.4f} {y:.4f} {z:.4f}"/><mass value="{mass}"/>'
            f'<inertia ixx="{inertia}" ixy="0" ixz="0" iyy="{inertia}" iyz="0" izz="{inertia}"/></inertial>')


def chest_urdf(g: ChestGeometry, rgba=(0.85, 0.85, 0.8, 1.0)) -> str:
    hx, hy, hz = g.half
    w = WALL / 2
    parts = [((0, 0, w), (hx, hy, w)),                          # bottom
             ((-hx + w, 0, hz), (w, hy, hz)),                   # back
             ((hx - w, 0, hz), (w, hy, hz)),                    # front
             ((0, hy - w, hz), (hx, w, hz)),                    # left
             ((0, -hy + w, hz), (hx, w, hz))]                   # right
    base = "".join(_box(c, h, rgba) for c, h in parts)
    if COUNTER:
        base += _box((0, 0, -COUNTER / 2), (hx, hy, COUNTER / 2), (0.55, 0.45, 0.35, 1))
    lid = _box((hx, 0, LID_T / 2), (hx, hy, LID_T / 2), (0.6, 0.6, 0.65, 1))
    # The handle: a bar along the lid's front edge, standing off it on two posts (a lip handle).
    bx = 2 * hx + HANDLE_RISE
    lid += _box((bx, 0, LID_T / 2), HANDLE, (0.2, 0.2, 0.2, 1))
    for sy in (1, -1):
        lid += _box((2 * hx + HANDLE_RISE / 2, sy * (HANDLE[1] - 0.006), LID_T / 2), (HANDLE_RISE / 2, 0.006, 0.005),
                    (0.2, 0.2, 0.2, 1))
    links = [f'<link name="base">{_inertial(0.0)}{base}</link>',
             # a real lid: its mass at its middle (gravity shuts it when it is nearly closed)
             f'<link name="lid">{_inertial(0.4, (hx, 0, LID_T / 2), round(0.4 * (2 * hx) ** 2 / 12, 5))}{lid}</link>']
    joints = [f'<joint name="hinge" type="revolute"><parent link="base"/><child link="lid"/>'
              f'<origin xyz="{-hx:.4f} 0 {2 * hz:.4f}"/><axis xyz="0 -1 0"/>'
              f'<limit lower="0" upper="{LID_MAX}" effort="50" velocity="3"/>'
              f'<dynamics damping="0.2" friction="0.05"/></joint>']
    if g.button:
        panel_half = (0.05, 0.05, hz)  # as tall as the chest: nothing beside the button is higher
        py = -hy - panel_half[1]
        links[0] = links[0].replace("</link>", _box((hx - panel_half[0], py, panel_half[2]), panel_half,
                                                        (0.3, 0.3, 0.3, 1)) + "</link>")
        links.append(f'<link name="button">{_inertial(0.02)}'
                     f'{_box((0, 0, 0), BUTTON_HALF, (0.8, 0.1, 0.1, 1))}</link>')
        joints.append(f'<joint name="press" type="prismatic"><parent link="base"/><child link="button"/>'
                      f'<origin xyz="{hx - panel_half[0]:.4f} {py:.4f} {2 * panel_half[2] + BUTTON_HALF[2]:.4f}"/>'
                      f'<axis xyz="0 0 1"/><limit lower="{-BUTTON_TRAVEL}" upper="0" effort="20" velocity="1"/>'
                      '</joint>')
    return f'<?xml version="1.0"?><robot name="chest">{"".join(links)}{"".join(joints)}</robot>'


#: How far (m) a drawer slides out, as a share of the carcass's depth, and how far out it is open.
DRAWER_TRAVEL = 0.75
DRAWER_OPEN = 0.6   # share of the travel: pulled out at least this far is open
DRAWER_SHUT = 0.012  # m: within this of shut is closed
PLATE = 0.014  # the drawer's front plate (thickness)


@dataclass(frozen=True)
class DrawerGeometry:
    half: tuple[float, float, float]  # outer half extents of the carcass

    @property
    def travel(self) -> float:
        return round(DRAWER_TRAVEL * 2 * self.half[0], 4)

    @property
    def box(self) -> tuple[float, float, float]:
        """Outer half extents of the drawer's box (behind its front plate), in the drawer's frame."""
        hx, hy, hz = self.half
        return (hx - WALL / 2 - 0.004, hy - WALL - 0.004, hz - WALL - 0.004)

    @property
    def box_centre(self) -> tuple[float, float, float]:
        """The drawer box's centre in the drawer link's frame (the carcass frame when shut)."""
        bx, _, bz = self.box
        return (self.half[0] - bx, 0.0, WALL + 0.002 + bz)

    @property
    def inner(self) -> tuple[float, float, float]:
        bx, by, bz = self.box
        return (bx - WALL, by - WALL, bz - WALL / 2)

    @property
    def handle(self) -> tuple[float, float, float]:
        """The handle bar's centre in the drawer link's frame."""
        return (self.half[0] + PLATE + HANDLE_RISE, 0.0, 2 * self.half[2] - HANDLE[2])


def drawer_urdf(g: DrawerGeometry, rgba=(0.55, 0.6, 0.65, 1.0)) -> str:
    hx, hy, hz = g.half
    w = WALL / 2
    parts = [((0, 0, w), (hx, hy, w)),                          # bottom
             ((0, 0, 2 * hz - w), (hx, hy, w)),                 # top
             ((-hx + w, 0, hz), (w, hy, hz)),                   # back
             ((0, hy - w, hz), (hx, w, hz)),                    # left
             ((0, -hy + w, hz), (hx, w, hz))]                   # right
    base = "".join(_box(c, h, rgba) for c, h in parts)
    bx, by, bz = g.box
    cx, _, cz = g.box_centre
    t = w
    wood = (0.75, 0.62, 0.45, 1)
    drawer = "".join(_box((cx + x, y, cz + z), h, wood) for (x, y, z), h in [
        ((0, 0, -bz + t), (bx, by, t)),                          # bottom
        ((-bx + t, 0, 0), (t, by, bz)),                          # back
        ((0, by - t, 0), (bx, t, bz)), ((0, -by + t, 0), (bx, t, bz)),  # sides
        ((bx - t, 0, 0), (t, by, bz))])                          # front wall of the box
    drawer += _box((hx + PLATE / 2, 0, hz), (PLATE / 2, hy, hz), wood)  # the front plate, full height
    hxb, _, hzb = g.handle
    drawer += _box((hxb, 0, hzb), HANDLE, (0.2, 0.2, 0.2, 1))
    for sy in (1, -1):
        drawer += _box((hx + PLATE + HANDLE_RISE / 2, sy * (HANDLE[1] - 0.006), hzb), (HANDLE_RISE / 2, 0.006, 0.005),
                       (0.2, 0.2, 0.2, 1))
    links = [f'<link name="base">{_inertial(0.0)}{base}</link>',
             f'<link name="drawer">{_inertial(0.6, (cx, 0, cz), 0.003)}{drawer}</link>']
    joint = (f'<joint name="slide" type="prismatic"><parent link="base"/><child link="drawer"/>'
             f'<origin xyz="0 0 0"/><axis xyz="1 0 0"/>'
             f'<limit lower="0" upper="{g.travel}" effort="50" velocity="1"/>'
             '<dynamics damping="2.0" friction="0.5"/></joint>')
    return f'<?xml version="1.0"?><robot name="drawer">{"".join(links)}{joint}</robot>'


def switch_urdf(half=(0.06, 0.06, 0.1)) -> str:
    hx, hy, hz = half
    post = _box((0, 0, hz), half, (0.4, 0.4, 0.45, 1))
    links = [f'<link name="base">{_inertial(0.0)}{post}</link>',
             f'<link name="button">{_inertial(0.02)}{_box((0, 0, 0), BUTTON_HALF, (0.8, 0.1, 0.1, 1))}</link>']
    joint = (f'<joint name="press" type="prismatic"><parent link="base"/><child link="button"/>'
             f'<origin xyz="0 0 {2 * hz + BUTTON_HALF[2]:.4f}"/><axis xyz="0 0 1"/>'
             f'<limit lower="{-BUTTON_TRAVEL}" upper="0" effort="20" velocity="1"/></joint>')
    return f'<?xml version="1.0"?><robot name="switch">{"".join(links)}{joint}</robot>'


def urdf_file(text: str) -> str:
    """Write ``text`` once per content into a cache folder and return its path."""
    folder = os.path.join(tempfile.gettempdir(), f"cabto-urdf-{os.getuid() if hasattr(os, 'getuid') else 0}")
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, hashlib.sha256(text.encode()).hexdigest()[:16] + ".urdf")
    if not os.path.exists(path):
        tmp = f"{path}.{os.getpid()}.tmp"
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, path)
    return path
