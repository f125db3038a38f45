"""Scene files (README "Scene files"): materials, which pairs interact, and per pair the law and its effects.

The C library parses and validates the file (errors name the key path); this module only hands its contents out.
"""
from __future__ import annotations

import os
from typing import Dict, NamedTuple, Optional, Tuple, Union

from . import _core
from .law import Law, Material

__all__ = ["SceneMaterial", "Scene"]


class SceneMaterial(NamedTuple):
    name: str
    material: Material
    density: float    # kg/m³, 0 if the scene gives none
    rigid_flat: bool  # a rigid wall rather than a deformable sphere material


class Scene:
    """An immutable, loaded scene (epc_scene). Laws it hands out belong to it and keep it alive."""

    def __init__(self, handle: "_core.Scene", origin: str) -> None:
        self._handle = handle
        self.origin = origin
        self.materials: Tuple[SceneMaterial, ...] = tuple(
            SceneMaterial(name, Material(*props), density, rigid)
            for name, props, density, rigid in (handle.material(i) for i in range(handle.material_count())))
        self._laws: Dict[Tuple[str, str], Optional[Law]] = {}

    @classmethod
    def from_file(cls, path: Union[str, os.PathLike]) -> "Scene":
        """epc_scene_load_file."""
        return cls(_core.Scene.load_file(os.fspath(path)), f"scene {os.fspath(path)!r}")

    @classmethod
    def from_string(cls, json: str) -> "Scene":
        """epc_scene_load_string."""
        return cls(_core.Scene.load_string(json), "a scene string")

    def material(self, name: str) -> SceneMaterial:
        for m in self.materials:
            if m.name == name:
                return m
        raise KeyError(name)

    def law(self, material1: str, material2: str) -> Optional[Law]:
        """The law between two materials (either order), or None if the scene says they do not interact."""
        key = (material1, material2)
        if key not in self._laws:
            handle = self._handle.law(material1, material2)
            self._laws[key] = None if handle is None else Law._borrowed(
                handle, f"{self.origin} for ({material1!r}, {material2!r})")
        return self._laws[key]

    def __repr__(self) -> str:
        return f"<Scene {self.origin}: materials {[m.name for m in self.materials]}>"
