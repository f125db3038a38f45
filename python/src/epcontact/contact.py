"""The per-contact handle (epc_contact): one contact that owns its history, for scripts and small problems.

For many contacts use Law.batch_update, which works on caller-owned arrays.
"""
from __future__ import annotations

import enum
from typing import NamedTuple, Optional, Sequence, Tuple

import numpy as np

from . import _core
from ._format import number
from .law import Law

__all__ = ["Branch", "Response", "Contact"]


class Branch(enum.IntEnum):
    """EPC_BRANCH_*: which part of the law produced the force."""

    SEPARATED = _core.BRANCH_SEPARATED  # no contact (overlap ≤ 0, or below the residual overlap)
    ELASTIC = _core.BRANCH_ELASTIC      # Hertz, never yielded
    PLASTIC = _core.BRANCH_PLASTIC      # virgin elastic-plastic loading at a new maximum overlap
    UNLOADING = _core.BRANCH_UNLOADING  # below the previous maximum (unloading or re-loading: the law keeps no direction)


Vector = Tuple[float, float, float]
_ZERO: Vector = (0.0, 0.0, 0.0)


class Response(NamedTuple):
    force: float           # N: the total normal force (≥ 0 unless damping pulls while the contact opens)
    stiffness: float       # dF/dδ of the normal law, N/m
    contact_radius: float  # m
    branch: Branch
    tangential_force: Vector = _ZERO  # on body 1, N (Effect.TANGENTIAL)
    rolling_torque: Vector = _ZERO    # on body 1, N m (Effect.ROLLING)


class Contact:
    """One contact of ``law`` with effective radius R* (m) and effective mass m* (kg, only for effects that need
    it). Use it from one thread at a time. Keeps its law alive."""

    __slots__ = ("law", "effective_radius", "effective_mass", "_handle")

    def __init__(self, law: Law, effective_radius: float, effective_mass: float = 0.0) -> None:
        self._handle = _core.Contact(law._handle, effective_radius, effective_mass)
        self.law = law
        self.effective_radius = float(effective_radius)
        self.effective_mass = float(effective_mass)

    def update(self, overlap: float, *, overlap_rate: Optional[float] = None,
               normal: Optional[Sequence[float]] = None, tangential_increment: Optional[Sequence[float]] = None,
               rotation_increment: Optional[Sequence[float]] = None) -> Response:
        """Advances to a new overlap (m). A rejected update raises and leaves the contact as it was.

        A law with effects needs their inputs (epc_contact_update_effects): overlap_rate (m/s, > 0 approaching)
        for damping, the unit normal (body 1 → 2) and the step's tangential displacement / rolling rotation
        increments for the tangential and rolling effects. Inputs not given are zero.
        """
        effect_inputs = (overlap_rate, normal, tangential_increment, rotation_increment)
        if not self.law.effects and all(x is None for x in effect_inputs):
            force, stiffness, contact_radius, branch = self._handle.update(overlap)  # epc_contact_update
            return Response(force, stiffness, contact_radius, Branch(branch))
        force, stiffness, contact_radius, branch, tangential, rolling = self._handle.update_effects(
            overlap, 0.0 if overlap_rate is None else overlap_rate, _ZERO if normal is None else tuple(normal),
            _ZERO if tangential_increment is None else tuple(tangential_increment),
            _ZERO if rotation_increment is None else tuple(rotation_increment))
        return Response(force, stiffness, contact_radius, Branch(branch), tangential, rolling)

    @property
    def branch(self) -> Branch:
        """Branch of the last successful update (SEPARATED before the first)."""
        return Branch(self._handle.branch)

    @property
    def state(self) -> np.ndarray:
        """A copy of the state (Law.state_slot_names says what each slot is). Assigning validates it first."""
        return self._handle.get_state()

    @state.setter
    def state(self, value) -> None:
        self._handle.set_state(value)

    def reset(self) -> None:
        """Back to a fresh, never-touched contact."""
        self._handle.reset()

    def __repr__(self) -> str:
        slots = ", ".join(f"{name}={number(v)}" for name, v in zip(self.law.state_slot_names, self.state))
        return (f"<Contact {self.law.name} effective_radius={number(self.effective_radius)} "
                f"effective_mass={number(self.effective_mass)} branch={self.branch.name} state=[{slots}]>")
