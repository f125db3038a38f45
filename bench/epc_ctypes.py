"""The compiled laws of libepcontact, called through ctypes (no Python re-implementation of any law).

Only what the report needs: the catalogue, law creation with a material and a second body, scales, per-contact
handles (update, state get/set) and epc_normal_impact. The struct layouts mirror capi/include/epcontact/epcontact.h;
ctypes lays them out with the C rules, and each struct's struct_size is set from ctypes.sizeof.
"""
import ctypes
import glob
import os

EPC_OK = 0
EPC_BODY_SPHERE = 1
EPC_BODY_RIGID_FLAT = 2
EPC_BRANCH_SEPARATED = 0
EPC_EFFECT_ADHESION = 8


class Material(ctypes.Structure):
    _fields_ = [("youngs_modulus", ctypes.c_double), ("poisson_ratio", ctypes.c_double),
                ("yield_stress", ctypes.c_double)]


class LawConfig(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_int64), ("law", ctypes.c_int32), ("second_body", ctypes.c_int32),
                ("material1", Material), ("material2", Material), ("yield_pressure_factor", ctypes.c_double),
                ("parameter_count", ctypes.c_int32), ("effects", ctypes.c_int32),
                ("parameters", ctypes.c_double * 8), ("restitution", ctypes.c_double),
                ("friction_coefficient", ctypes.c_double), ("rolling_friction", ctypes.c_double),
                ("rolling_model", ctypes.c_int32), ("limit_damping", ctypes.c_int32),
                ("surface_energy", ctypes.c_double), ("adhesion_model", ctypes.c_int32)]


class PaddedLawConfig(ctypes.Structure):
    """Room for a library whose epc_law_config has grown: epc_law_config_init_v3 writes the library's sizeof."""
    _fields_ = [("config", LawConfig), ("room", ctypes.c_char * 1024)]


class LawScales(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_int64), ("effective_modulus", ctypes.c_double),
                ("yield_pressure", ctypes.c_double), ("yield_overlap", ctypes.c_double),
                ("yield_force", ctypes.c_double), ("max_overlap", ctypes.c_double),
                ("tabor_number", ctypes.c_double)]


class LawInfo(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_int64), ("law", ctypes.c_int32), ("closed_form", ctypes.c_int32),
                ("state_size", ctypes.c_int64), ("name", ctypes.c_char_p), ("source", ctypes.c_char_p)]


class ImpactResult(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_int64), ("restitution", ctypes.c_double), ("max_overlap", ctypes.c_double),
                ("max_force", ctypes.c_double), ("contact_time", ctypes.c_double), ("time_step", ctypes.c_double),
                ("steps", ctypes.c_int64)]


class EpcError(RuntimeError):
    def __init__(self, status, message):
        super().__init__(message)
        self.status = status


def find_library(build_dir):
    """libepcontact.so.1 of a build tree: <build>/capi first, else the first one found below <build>."""
    direct = os.path.join(build_dir, "capi", "libepcontact.so.1")
    if os.path.exists(direct):
        return direct
    found = sorted(glob.glob(os.path.join(build_dir, "**", "libepcontact.so.1"), recursive=True))
    if not found:
        raise FileNotFoundError(f"no libepcontact.so.1 below {build_dir}: build the target `epcontact` first")
    return found[0]


class Library:
    def __init__(self, path):
        self.path = path
        lib = self.lib = ctypes.CDLL(path)
        p = ctypes.POINTER
        vp = ctypes.c_void_p
        sig = {
            "epc_status_string": (ctypes.c_char_p, [ctypes.c_int32]),
            "epc_last_error": (ctypes.c_char_p, []),
            "epc_version_string": (ctypes.c_char_p, []),
            "epc_law_count": (ctypes.c_int32, []),
            "epc_law_info_get": (ctypes.c_int32, [ctypes.c_int32, p(LawInfo)]),
            "epc_law_config_init_v3": (ctypes.c_int32, [p(LawConfig)]),  # given a PaddedLawConfig's first member
            "epc_law_create": (ctypes.c_int32, [p(LawConfig), p(vp)]),
            "epc_law_destroy": (None, [p(vp)]),
            "epc_law_state_size": (ctypes.c_int32, [vp, p(ctypes.c_int64)]),
            "epc_law_scales_get": (ctypes.c_int32, [vp, ctypes.c_double, p(LawScales)]),
            "epc_contact_create": (ctypes.c_int32, [vp, ctypes.c_double, ctypes.c_double, p(vp)]),
            "epc_contact_destroy": (None, [p(vp)]),
            "epc_contact_update": (ctypes.c_int32, [vp, ctypes.c_double, p(ctypes.c_double), p(ctypes.c_double),
                                                    p(ctypes.c_double)]),
            "epc_contact_reset": (ctypes.c_int32, [vp]),
            "epc_contact_get_state": (ctypes.c_int32, [vp, p(ctypes.c_double), ctypes.c_int64]),
            "epc_contact_set_state": (ctypes.c_int32, [vp, p(ctypes.c_double), ctypes.c_int64]),
            "epc_normal_impact": (ctypes.c_int32, [vp, ctypes.c_double, ctypes.c_double, ctypes.c_double,
                                                   ctypes.c_double, p(ImpactResult)]),
        }
        for name, (restype, argtypes) in sig.items():
            function = getattr(lib, name)
            function.restype = restype
            function.argtypes = argtypes

    def check(self, status, what):
        if status != EPC_OK:
            raise EpcError(status, f"{what}: {self.lib.epc_status_string(status).decode()}: "
                                   f"{self.lib.epc_last_error().decode()}")

    def version(self):
        return self.lib.epc_version_string().decode()

    def catalogue(self):
        """[(law id, name, state doubles)] in catalogue order."""
        laws = []
        for index in range(self.lib.epc_law_count()):
            info = LawInfo(struct_size=ctypes.sizeof(LawInfo))
            self.check(self.lib.epc_law_info_get(index, ctypes.byref(info)), f"epc_law_info_get({index})")
            laws.append((info.law, info.name.decode(), info.state_size))
        return laws

    def law(self, law_id, youngs_modulus, poisson_ratio, yield_stress, second_body=EPC_BODY_RIGID_FLAT,
            surface_energy=0.0, material2=None, parameters=()):
        """surface_energy > 0 (J/m², each surface) creates the law with EPC_EFFECT_ADHESION. material2, a tuple
        (E, nu, sigma_y), is the second sphere of a pair of different materials (second_body then a sphere).
        parameters: the law's own parameters in order (epc_law_config.parameters; 0 selects a default)."""
        return Law(self, law_id, youngs_modulus, poisson_ratio, yield_stress, second_body, surface_energy, material2,
                   parameters)


class Law:
    """One compiled law for one material pair (the second body a rigid flat by default, as in the FEM cases)."""

    def __init__(self, library, law_id, youngs_modulus, poisson_ratio, yield_stress, second_body, surface_energy=0.0,
                 material2=None, parameters=()):
        self.library = library
        lib = library.lib
        padded = PaddedLawConfig()
        library.check(lib.epc_law_config_init_v3(ctypes.byref(padded.config)), "epc_law_config_init_v3")
        config = padded.config
        if config.struct_size != ctypes.sizeof(LawConfig):
            raise EpcError(-2, f"epc_law_config is {config.struct_size} bytes in {library.path} but "
                               f"{ctypes.sizeof(LawConfig)} in bench/epc_ctypes.py: update the mirror of the header")
        config.law = law_id
        config.second_body = EPC_BODY_SPHERE if material2 is not None else second_body
        config.material1 = Material(youngs_modulus, poisson_ratio, yield_stress)
        config.material2 = Material(*material2) if material2 is not None else config.material1
        config.parameter_count = len(parameters)
        for k, v in enumerate(parameters):
            config.parameters[k] = v
        if surface_energy:
            config.effects |= EPC_EFFECT_ADHESION
            config.surface_energy = surface_energy
        self.handle = ctypes.c_void_p()
        library.check(lib.epc_law_create(ctypes.byref(config), ctypes.byref(self.handle)), f"epc_law_create({law_id})")
        size = ctypes.c_int64()
        library.check(lib.epc_law_state_size(self.handle, ctypes.byref(size)), "epc_law_state_size")
        self.state_size = size.value

    def close(self):
        if self.handle:
            self.library.lib.epc_law_destroy(ctypes.byref(self.handle))

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    def scales(self, effective_radius):
        s = LawScales(struct_size=ctypes.sizeof(LawScales))
        self.library.check(self.library.lib.epc_law_scales_get(self.handle, effective_radius, ctypes.byref(s)),
                           "epc_law_scales_get")
        return s

    def contact(self, effective_radius, effective_mass=0.0):
        return Contact(self, effective_radius, effective_mass)

    def impact(self, effective_radius, effective_mass, velocity, time_step=0.0):
        r = ImpactResult(struct_size=ctypes.sizeof(ImpactResult))
        self.library.check(self.library.lib.epc_normal_impact(self.handle, effective_radius, effective_mass, velocity,
                                                              time_step, ctypes.byref(r)), "epc_normal_impact")
        return r


class Contact:
    def __init__(self, law, effective_radius, effective_mass):
        self.law = law
        self.lib = law.library.lib
        self.handle = ctypes.c_void_p()
        law.library.check(self.lib.epc_contact_create(law.handle, effective_radius, effective_mass,
                                                      ctypes.byref(self.handle)), "epc_contact_create")
        self._force = ctypes.c_double()
        self._force_ref = ctypes.byref(self._force)

    def __del__(self):
        try:
            if self.handle:
                self.lib.epc_contact_destroy(ctypes.byref(self.handle))
        except Exception:
            pass

    def update(self, overlap):
        status = self.lib.epc_contact_update(self.handle, overlap, self._force_ref, None, None)
        if status != EPC_OK:
            self.law.library.check(status, f"epc_contact_update({overlap!r})")
        return self._force.value

    def path(self, overlaps):
        """Forces along a sequence of overlaps (the state carries over from call to call)."""
        return [self.update(float(d)) for d in overlaps]

    def reset(self):
        self.law.library.check(self.lib.epc_contact_reset(self.handle), "epc_contact_reset")

    def get_state(self):
        n = max(self.law.state_size, 1)
        buffer = (ctypes.c_double * n)()
        self.law.library.check(self.lib.epc_contact_get_state(self.handle, buffer, n), "epc_contact_get_state")
        return list(buffer)[:self.law.state_size]

    def set_state(self, state):
        n = self.law.state_size
        buffer = (ctypes.c_double * max(n, 1))(*state)
        self.law.library.check(self.lib.epc_contact_set_state(self.handle, buffer, n), "epc_contact_set_state")
