/*
 * epcontact — normal contact force–displacement laws for elastic–plastic spheres.
 *
 * The stable C ABI. Everything a host (DEM code, FEM user subroutine, Python, Fortran, a dlopen loader)
 * needs goes through this header. Rules that hold for every function:
 *
 *   - SI units everywhere (m, N, Pa, kg, s).
 *   - Every function that can fail returns an int32_t status: EPC_OK (0) or a negative EPC_ERR_* code.
 *     On failure, epc_last_error() returns a thread-local message naming the offending parameter and value,
 *     and NO output or state passed to the call has been modified ("a rejected call leaves state untouched").
 *   - No C++ exception, no C++ type and no `bool` cross this boundary; no varargs; no struct is returned by value.
 *   - Structs passed in start with `struct_size` (set it to sizeof(the struct)); they only ever grow at the end.
 *     A library accepts every struct_size it ever published (a shorter struct gets defaults for the tail), and an
 *     *_init function keeps writing the size it was published with: a grown struct gets a new *_init entry
 *     point, so a caller compiled against an older header is never written past its struct.
 *   - Counts and strides are int64_t. Strides are in elements (doubles), not bytes.
 *
 * Conventions (README, docs/physics.md): the overlap δ ≥ 0 is the total approach of the two centres;
 * a negative overlap is separation (force 0), not an error. The force is the repulsive normal force, ≥ 0, with two
 * documented exceptions: `luding` with a cohesion stiffness, EPC_EFFECT_ADHESION, and damping without limit_damping.
 * Effective radius R* (1/R* = 1/R1 + 1/R2; a sphere on a flat: R* = R1) and effective mass m* are per
 * contact; the materials, and hence E* and the contact yield pressure p_y, belong to the law.
 *
 * Stable API: everything in this header is part of ABI version EPC_ABI_VERSION unless marked EXPERIMENTAL.
 */
#ifndef EPCONTACT_EPCONTACT_H
#define EPCONTACT_EPCONTACT_H

#include <stdint.h>

#include "epcontact/epcontact_export.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------------------------------
 * Versions. EPC_VERSION_NUMBER = MAJOR*10000 + MINOR*100 + PATCH, the same encoding as epc_version().
 * EPC_ABI_VERSION is the ABI major; it is the number in the shared library's soname (libepcontact.so.N).
 * ------------------------------------------------------------------------------------------------------- */
#define EPC_VERSION_MAJOR 0
#define EPC_VERSION_MINOR 3
#define EPC_VERSION_PATCH 0
#define EPC_VERSION_NUMBER (EPC_VERSION_MAJOR * 10000 + EPC_VERSION_MINOR * 100 + EPC_VERSION_PATCH)
#define EPC_ABI_VERSION 1

EPC_API int32_t epc_version(void);            /* EPC_VERSION_NUMBER of the library actually loaded */
EPC_API const char* epc_version_string(void); /* "MAJOR.MINOR.PATCH", static storage */
EPC_API int32_t epc_abi_version(void);        /* EPC_ABI_VERSION of the library actually loaded */

/* ---------------------------------------------------------------------------------------------------------
 * Status codes: signed (Fortran has no unsigned), explicit values, never reused.
 * ------------------------------------------------------------------------------------------------------- */
#define EPC_OK 0
#define EPC_ERR_NULL_POINTER (-1)     /* a required pointer argument is NULL */
#define EPC_ERR_STRUCT_SIZE (-2)      /* struct_size does not match a size this library knows */
#define EPC_ERR_INVALID_ARGUMENT (-3) /* NaN, Inf, or a value outside its documented range */
#define EPC_ERR_UNKNOWN_LAW (-4)      /* law id or name not known to this library */
#define EPC_ERR_OVERLAP_RANGE (-5)    /* overlap beyond the range the law accepts (see epc_law_scales) */
#define EPC_ERR_INVALID_STATE (-6)    /* a per-contact state slot holds a value no update could produce */
#define EPC_ERR_ABI_VERSION (-7)      /* the requested ABI version cannot be served */
#define EPC_ERR_UNSUPPORTED (-8)      /* a combination (law, effects, second body) this library rejects */
#define EPC_ERR_CAPACITY (-9)         /* a caller-provided buffer is too small */
#define EPC_ERR_OUT_OF_MEMORY (-10)   /* allocation failed (only create functions allocate) */
#define EPC_ERR_NO_CONVERGENCE (-11)  /* an iterative routine (impact integration) did not finish */
#define EPC_ERR_INTERNAL (-99)        /* a bug: an unexpected condition was caught at the boundary */

/* Name of a status code ("EPC_ERR_INVALID_ARGUMENT: ..."), static storage; never NULL. */
EPC_API const char* epc_status_string(int32_t status);
/* Detail message of the last failing call on this thread ("" if none yet); valid until the next failing call
 * on the same thread. Thread-local: calls on other threads do not overwrite it. */
EPC_API const char* epc_last_error(void);

/* ---------------------------------------------------------------------------------------------------------
 * Threads. Promises, checked by tests/threads under ThreadSanitizer:
 *   - The library keeps no mutable global state and takes no lock; its only per-thread state is the message
 *     of epc_last_error(), which calls on other threads never overwrite.
 *   - An epc_law and an epc_scene are immutable once created: any number of threads may use one at the same
 *     time (queries, epc_contact_create, epc_batch_update, epc_normal_impact, epc_scene_law), and the results
 *     are bit-identical to the same calls made one after the other.
 *   - Concurrent epc_batch_update calls, on one law or several, are safe when their state and output arrays do
 *     not overlap (e.g. disjoint slices of one host array); they may share input arrays.
 *   - An epc_contact is used by one thread at a time; different contacts, even of one law, run concurrently.
 *   - Creating and destroying distinct objects may happen on any threads at once; destroy a law or a scene only
 *     after every call that uses it (or a contact of it) has returned.
 *   - epc_batch_update and the contact updates never allocate memory (a failing call may, for its message).
 * ------------------------------------------------------------------------------------------------------- */

/* ---------------------------------------------------------------------------------------------------------
 * Laws. Ids are stable and never reused; a library may not ship every id (epc_law_info tells).
 * ------------------------------------------------------------------------------------------------------- */
#define EPC_LAW_HERTZ 1    /* elastic Hertz (1882) */
#define EPC_LAW_THORNTON 2 /* Thornton (1997): Hertz, linear plastic, Hertzian unloading on R_un */
#define EPC_LAW_RATHBONE 3 /* Rathbone-type law (structure of Rathbone et al. 2015), epcontact's FEM calibration */
#define EPC_LAW_JACKSON_GREEN 4 /* Jackson & Green (2005) loading; unloading Jackson-Chusoipin-Green or Etsion et al. */
#define EPC_LAW_BRAKE 5         /* Brake-type four-regime law (structure of Brake 2012, epcontact constants) */
#define EPC_LAW_KOGUT_ETSION 6  /* Kogut & Etsion (2002) loading fits; unloading Etsion et al. (2005) or Thornton */
#define EPC_LAW_WALTON_BRAUN 7  /* Walton & Braun (1986) linear hysteretic spring, K_U = K_L/e^2 */
#define EPC_LAW_LUDING 8        /* Luding (2008) as LIGGGHTS hooke/hysteresis; opt-in linear cohesion (F < 0) */
#define EPC_LAW_FEM_TABLE 9     /* reference: interpolates epcontact's CalculiX FEM curves (table), FEM unloading */

/* Second body of the pair. */
#define EPC_BODY_SPHERE 1     /* a deformable sphere with material2 */
#define EPC_BODY_RIGID_FLAT 2 /* a rigid flat (wall): E2 → ∞, R2 → ∞; material2 is ignored */

/* Branch of the force–displacement law that produced the last force. */
#define EPC_BRANCH_SEPARATED 0 /* no contact: overlap ≤ 0, or below the residual overlap after unloading */
#define EPC_BRANCH_ELASTIC 1   /* elastic (Hertz) loading or unloading of a contact that has never yielded */
#define EPC_BRANCH_PLASTIC 2   /* virgin elastic–plastic loading at a new maximum overlap */
#define EPC_BRANCH_UNLOADING 3 /* below the previous maximum, on the elastic unloading curve. The law keeps no
                                  direction, so unloading and re-loading both report this; a caller that knows
                                  the direction (the CLI does) may call the increasing part "reloading". */

typedef struct epc_material {
    double youngs_modulus; /* E, Pa, finite > 0 */
    double poisson_ratio;  /* ν, in [0, 0.5) */
    double yield_stress;   /* σ_y, Pa, finite > 0 for laws that yield; elastic laws ignore it (but reject NaN/Inf) */
} epc_material;

#define EPC_MAX_LAW_PARAMETERS 8

/* Effects composed around the normal law, chosen at law creation (bits of epc_law_config.effects). A law pays
 * time and state only for the effects it was created with: each combination runs its own specialised kernel, and
 * the state holds only the slots the chosen effects need (epc_law_state_size / epc_law_state_slot_name). */
#define EPC_EFFECT_DAMPING 1    /* viscous normal damping from a restitution target (needs overlap_rate, mass) */
#define EPC_EFFECT_TANGENTIAL 2 /* Mindlin no-slip tangential spring k_t = 8 G* a with the Coulomb limit */
#define EPC_EFFECT_ROLLING 4    /* rolling resistance (model in rolling_model) */
#define EPC_EFFECT_ADHESION 8   /* JKR adhesion from the surface energy (surface_energy; since 0.2.0): the normal force
                                   may pull (F < 0), and a contact persists at negative overlap down to its pull-off
                                   point (docs/physics.md, the adhesion effect) */

/* Adhesion models (epc_law_config.adhesion_model; since 0.3.0). 0 is the default, JKR. Which one applies: the Tabor
 * number of epc_law_scales (DMT for μ ≲ 0.1, JKR for μ ≳ 5; docs/physics.md, the adhesion effect). */
#define EPC_ADHESION_JKR 1 /* Johnson, Kendall & Roberts 1971: compliant pairs, a neck that holds to negative overlap */
#define EPC_ADHESION_DMT 2 /* Derjaguin, Muller & Toporov 1975: stiff pairs, F = F_Hertz − 2π w R*, pull-off
                              2π w R* = 4π Γ R* at zero overlap */

#define EPC_ROLLING_CONSTANT_TORQUE 1 /* |M_r| = μ_r R* F_n against the relative rolling direction */
#define EPC_ROLLING_EPSD 2            /* elastic–plastic spring-dashpot: spring k_r, capped at μ_r R* F_n */

typedef struct epc_law_config {
    int64_t struct_size;          /* sizeof(epc_law_config) */
    int32_t law;                  /* EPC_LAW_* */
    int32_t second_body;          /* EPC_BODY_SPHERE or EPC_BODY_RIGID_FLAT */
    epc_material material1;       /* the first sphere */
    epc_material material2;       /* the second sphere; ignored for EPC_BODY_RIGID_FLAT */
    double yield_pressure_factor; /* A_y in p_y = A_y σ_y. 0 selects the project default A_y(ν) = 1.295 exp(0.736 ν)
                                     (Jackson & Green 2005); otherwise finite, in [0.1, 10]. For two deformable
                                     bodies p_y is the smaller of the two bodies' A_y σ_y (the softer yields). */
    int32_t parameter_count;      /* how many of parameters[] are set; the rest take the law's defaults */
    int32_t effects;              /* bit set of EPC_EFFECT_*; 0 = the bare normal law */
    double parameters[EPC_MAX_LAW_PARAMETERS]; /* law-specific, see epc_law_parameter_name(); 0 for laws with none */
    /* Effect parameters; those of effects not selected are ignored. */
    double restitution;           /* EPC_EFFECT_DAMPING: target normal restitution e in (0, 1] */
    double friction_coefficient;  /* EPC_EFFECT_TANGENTIAL: Coulomb μ, finite ≥ 0 */
    double rolling_friction;      /* EPC_EFFECT_ROLLING: μ_r, finite ≥ 0 (torque limit μ_r R* F_n) */
    int32_t rolling_model;        /* EPC_EFFECT_ROLLING: EPC_ROLLING_CONSTANT_TORQUE or EPC_ROLLING_EPSD */
    int32_t limit_damping;        /* EPC_EFFECT_DAMPING: 0 (default) lets the dashpot pull briefly as the contact opens,
                                     as LIGGGHTS and LAMMPS do by default, so the restitution target holds;
                                     1 clamps the total normal force at ≥ 0 (LAMMPS `limit_damping`), which
                                     returns more energy than the target says. */
    /* since 0.2.0 (a 0.1.0-sized config, which ends before this field, is accepted: no adhesion) */
    double surface_energy;        /* EPC_EFFECT_ADHESION: Γ, the surface energy of EACH of the two surfaces, J/m², in
                                     [1e-9, 1e3]; the work of adhesion is w = 2Γ and the JKR pull-off force
                                     (3/2) π w R* = 3 π Γ R* (Thornton & Ning 1998). Dissimilar surfaces: give the
                                     pair's Γ = w/2, e.g. √(Γ1 Γ2). Without EPC_EFFECT_ADHESION it must be
                                     0: any other value is refused (EPC_ERR_INVALID_ARGUMENT), not ignored. */
    /* since 0.3.0 (a 0.1.0- or 0.2.0-sized config, which ends before this field, is accepted: JKR) */
    int32_t adhesion_model;       /* EPC_EFFECT_ADHESION: 0 (default) or EPC_ADHESION_JKR, or EPC_ADHESION_DMT; without
                                     EPC_EFFECT_ADHESION it must be 0 (any other value is refused) */
} epc_law_config;

/* Fills *config with defaults: struct_size set, law Hertz, rigid flat, both materials zero (must be set),
 * project-default yield pressure, no extra parameters, no effects (restitution 1, μ = μ_r = 0, EPSD rolling).
 * Writes the 0.1.0 struct (struct_size = offsetof(epc_law_config, surface_energy)), so that a caller compiled
 * against 0.1.0 is never written past its struct; use epc_law_config_init_v2 for the whole struct. */
EPC_API int32_t epc_law_config_init(epc_law_config* config);
/* The same defaults for the 0.2.0 struct (struct_size = offsetof(epc_law_config, adhesion_model)), surface_energy 0
 * (since 0.2.0). */
EPC_API int32_t epc_law_config_init_v2(epc_law_config* config);
/* The same defaults for the whole struct (struct_size = sizeof(epc_law_config)), adhesion_model 0 = JKR (since
 * 0.3.0). */
EPC_API int32_t epc_law_config_init_v3(epc_law_config* config);

typedef struct epc_law epc_law;         /* opaque, immutable after creation: share it freely across threads */
typedef struct epc_contact epc_contact; /* opaque per-contact handle: one thread at a time per handle */

/* Creates a law from a validated config. On failure *law is set to NULL. */
EPC_API int32_t epc_law_create(const epc_law_config* config, epc_law** law);
/* Destroys *law and sets *law = NULL. NULL-safe for law and *law; destroying twice through the same pointer is
 * harmless. Contacts created from the law must be destroyed first. */
EPC_API void epc_law_destroy(epc_law** law);
/* The law id the law was created with. */
EPC_API int32_t epc_law_id(const epc_law* law, int32_t* id);

/* Doubles of per-contact state the law keeps (0 for Hertz, 2 for Thornton). An all-zero state is a fresh,
 * never-touched contact for every law, so hosts may zero-fill new history. */
EPC_API int32_t epc_law_state_size(const epc_law* law, int64_t* size);
/* Name of state slot `slot` (e.g. "max_overlap_m"), static storage. The normal law's slots come first, then
 * those of each selected effect in the order damping, tangential, rolling, adhesion. */
EPC_API int32_t epc_law_state_slot_name(const epc_law* law, int64_t slot, const char** name);
/* How slot `slot` transforms when the two bodies of the contact swap roles: *sign = +1 (a scalar such as the
 * maximum overlap: unchanged) or −1 (a vector component such as the tangential force on body 1: negated). */
EPC_API int32_t epc_law_state_slot_swap_sign(const epc_law* law, int64_t slot, int32_t* sign);
/* The version of the law's state layout (since 0.2.0): the meaning, order and count of its slots. Store it with
 * saved states and compare it before epc_contact_set_state: a state of the same law, effects and layout version
 * continues exactly where it stopped in any later library (the ABI policy, docs/state.md). It is 1 for every law
 * and effect combination of 0.1.0 and 0.2.0, and grows only when a part of the state changes. */
EPC_API int32_t epc_law_state_layout_version(const epc_law* law, int32_t* version);
/* The effects the law was created with (bits of EPC_EFFECT_*). */
EPC_API int32_t epc_law_effects(const epc_law* law, int32_t* effects);

/* Scales of the law for a contact of effective radius R* (they are what the laws are normalised by). */
typedef struct epc_law_scales {
    int64_t struct_size;      /* sizeof(epc_law_scales) */
    double effective_modulus; /* E*, Pa: 1/E* = (1−ν1²)/E1 + (1−ν2²)/E2 (rigid flat: second term 0) */
    double yield_pressure;    /* p_y = A_y σ_y, Pa (0 for laws without yield) */
    double yield_overlap;     /* δ_y = R* (π p_y / (2E*))², Rathbone et al. (2015) Eq. 2 (0 without yield) */
    double yield_force;       /* F_y = (4/3) E* √R* δ_y^{3/2} (0 without yield) */
    double max_overlap;       /* the largest overlap the law accepts: beyond it updates fail EPC_ERR_OVERLAP_RANGE */
    /* since 0.3.0 (a 0.1.0-sized struct, which ends before this field, is accepted and filled up to its end) */
    double tabor_number;      /* EPC_EFFECT_ADHESION: Tabor's μ = (R* w² / (E*² z0³))^{1/3}, w = 2Γ, z0 = 0.4 nm (μ
                                 scales as 1/z0); DMT for μ ≲ 0.1, JKR for μ ≳ 5 (0 without adhesion) */
} epc_law_scales;
EPC_API int32_t epc_law_scales_get(const epc_law* law, double effective_radius, epc_law_scales* scales);

/* Law catalogue, for listings: index runs from 0 to epc_law_count()-1. */
typedef struct epc_law_info {
    int64_t struct_size;    /* sizeof(epc_law_info) */
    int32_t law;            /* EPC_LAW_* */
    int32_t closed_form;    /* 1 = closed form per update, 0 = iterative */
    int64_t state_size;     /* doubles per contact */
    const char* name;       /* "thornton", static storage */
    const char* source;     /* citation, static storage */
} epc_law_info;
EPC_API int32_t epc_law_count(void);
EPC_API int32_t epc_law_info_get(int32_t index, epc_law_info* info);
/* Law id from its name ("hertz", "thornton", ...). */
EPC_API int32_t epc_law_from_name(const char* name, int32_t* law);
/* Name of law-specific parameter k of law `law` (EPC_ERR_INVALID_ARGUMENT if k is past the law's count). */
EPC_API int32_t epc_law_parameter_name(int32_t law, int32_t k, const char** name);

/* Law parameters by name (docs/physics.md "Law parameters"). Each law declares its parameters once: name, meaning,
 * default and range. Parameter k of a law is epc_law_config.parameters[k]: the positional slots and the named calls
 * are two views of the same numbers. A slot of 0 (or past parameter_count) takes the default; no parameter accepts 0
 * as anything but its default, so 0 always means "the default". */
#define EPC_PARAMETER_REAL 0   /* a real number in [minimum, maximum] (ends open or closed as the info says) */
#define EPC_PARAMETER_CHOICE 1 /* a model selector: one of the whole numbers minimum, minimum + 1, ..., maximum */

typedef struct epc_law_parameter_info {
    int64_t struct_size;       /* sizeof(epc_law_parameter_info) */
    const char* name;          /* "max_stiffness_ratio", static storage */
    const char* description;   /* its meaning and, for a derived default, the rule; static storage */
    const char* unit;          /* "N/m", or "" for a ratio or a selector; static storage */
    double default_value;      /* what a slot of 0 selects; 0 when default_derived = 1 */
    double minimum;            /* a given value v satisfies minimum < v, or minimum <= v if minimum_inclusive */
    double maximum;            /* and v < maximum, or v <= maximum if maximum_inclusive (+Inf: any finite v) */
    int32_t minimum_inclusive; /* 0 or 1 */
    int32_t maximum_inclusive; /* 0 or 1 */
    int32_t kind;              /* EPC_PARAMETER_REAL or EPC_PARAMETER_CHOICE */
    int32_t default_derived;   /* 1: the default is computed at law creation from the materials (and per contact
                                  from R*), as the description says; some laws also check a given value against a
                                  limit of the materials then (brake: plastic_onset_ratio > 9 (H/p_y)^2) */
} epc_law_parameter_info;

/* How many parameters law `law` takes (0 for hertz); EPC_ERR_UNKNOWN_LAW for an id this library does not ship. */
EPC_API int32_t epc_law_parameter_count(int32_t law, int32_t* count);
/* Name, meaning, default and range of parameter k of law `law` (EPC_ERR_INVALID_ARGUMENT if k is past the count). */
EPC_API int32_t epc_law_parameter_info_get(int32_t law, int32_t k, epc_law_parameter_info* info);
/* Index k of the parameter called `name` of law `law`; EPC_ERR_INVALID_ARGUMENT naming the law's parameters if it
 * has none of that name. */
EPC_API int32_t epc_law_parameter_index(int32_t law, const char* name, int32_t* k);
/* Sets parameter `name` of the law config->law (set the law first) to `value`: writes parameters[k], raises
 * parameter_count to k + 1 if it was lower and zeroes (defaults) the slots it newly covers. An unknown name, a
 * value outside the range (NaN, Inf) or a parameter_count outside [0, EPC_MAX_LAW_PARAMETERS] fails with
 * EPC_ERR_INVALID_ARGUMENT naming the parameter and the value (EPC_ERR_UNKNOWN_LAW for an unknown law), and the
 * config is untouched. A value of 0 is accepted only where 0 is the default. */
EPC_API int32_t epc_law_config_set_parameter(epc_law_config* config, const char* name, double value);

/* Effective radius 1/R* = 1/R1 + 1/R2 of two spheres (both finite > 0). A sphere on a flat has R* = R1. */
EPC_API int32_t epc_effective_radius(double radius1, double radius2, double* effective_radius);
/* Effective mass m* = m1 m2 / (m1 + m2) (both finite > 0). A sphere on a fixed wall has m* = m1. */
EPC_API int32_t epc_effective_mass(double mass1, double mass2, double* effective_mass);

/* ---------------------------------------------------------------------------------------------------------
 * Per-contact handle: owns its state. Thread rule: a handle may be used by one thread at a time; different
 * handles (even of the same law) may be used concurrently.
 * ------------------------------------------------------------------------------------------------------- */
/* effective_mass is used only by laws with effects that need it (damping); otherwise pass 0 (finite ≥ 0). */
EPC_API int32_t epc_contact_create(const epc_law* law, double effective_radius, double effective_mass,
                                   epc_contact** contact);
/* Destroys *contact and sets *contact = NULL; NULL-safe. */
EPC_API void epc_contact_destroy(epc_contact** contact);
/* Advances the contact to a new overlap (m). Writes the force (N); stiffness dF/dδ (N/m) and the current contact
 * radius (m) only if the pointers are non-NULL. On failure nothing is written and the state is unchanged.
 * A law with effects that need inputs (damping, tangential, rolling) needs epc_contact_update_effects; adhesion
 * needs none. */
EPC_API int32_t epc_contact_update(epc_contact* contact, double overlap, double* force, double* stiffness,
                                   double* contact_radius);
/* The same update with the inputs and outputs of effects (see epc_batch for their meaning). Fields of effects
 * the law was not created with are ignored (inputs) or set to 0 (outputs). */
typedef struct epc_contact_input {
    int64_t struct_size; /* sizeof(epc_contact_input) */
    double overlap;
    double overlap_rate;
    double normal[3];
    double tangential_increment[3];
    double rotation_increment[3];
} epc_contact_input;
typedef struct epc_contact_output {
    int64_t struct_size; /* sizeof(epc_contact_output) */
    double force;
    double stiffness;
    double contact_radius;
    int32_t branch;
    int32_t reserved;
    double tangential_force[3];
    double rolling_torque[3];
} epc_contact_output;
EPC_API int32_t epc_contact_update_effects(epc_contact* contact, const epc_contact_input* input,
                                           epc_contact_output* output);
/* Branch of the last successful update (EPC_BRANCH_SEPARATED before the first). */
EPC_API int32_t epc_contact_branch(const epc_contact* contact, int32_t* branch);
/* Back to a fresh contact (state zeroed). */
EPC_API int32_t epc_contact_reset(epc_contact* contact);
/* Copies the state out (capacity ≥ state size, else EPC_ERR_CAPACITY) / in (count == state size; validated). */
EPC_API int32_t epc_contact_get_state(const epc_contact* contact, double* state, int64_t capacity);
EPC_API int32_t epc_contact_set_state(epc_contact* contact, const double* state, int64_t count);

/* ---------------------------------------------------------------------------------------------------------
 * Batched evaluation of `count` contacts of one law over caller-owned arrays (structure of arrays).
 * The library never allocates in this call. Element i of an array `x` with stride s is x[i*s];
 * a stride of 0 broadcasts element 0 (inputs only). State slot k of contact i is
 * state[k*state_slot_stride + i*state_contact_stride]: SoA hosts pass (slot_stride = count, contact_stride = 1),
 * AoS hosts such as LAMMPS history pass (slot_stride = 1, contact_stride = state size).
 * Aliasing: an output (force, stiffness, contact_radius) may be the very same array as `overlap` (same pointer,
 * same stride: evaluation in place); no other arrays may overlap in memory.
 * All inputs and the state are validated before anything is written: on failure nothing is written, the state
 * is unchanged, and the message names the first offending contact index and value.
 * Thread rule: concurrent calls on the same law are fine if their state and output arrays do not overlap.
 * Vector kernel: on x86-64 the laws hertz, thornton, rathbone, walton_braun, luding, brake, kogut_etsion and jackson_green, bare or
 * with EPC_EFFECT_DAMPING, EPC_EFFECT_TANGENTIAL and/or EPC_EFFECT_ADHESION (JKR or DMT), run several contacts per instruction on the best
 * instruction set the CPU has (SSE4, AVX2 or AVX-512, chosen at run time); other laws, rolling resistance, kogut_etsion and
 * jackson_green with adhesion, and other CPUs run the scalar kernel. Both give the same bits as epc_contact_update,
 * except the vector kernel on kogut_etsion and jackson_green, whose fits take a vector exp, log and pow there: the
 * force within 1e-14 relative of the contact's largest force so far, the stiffness within 1e-12
 * (docs/architecture.md). The
 * environment variable EPCONTACT_BATCH_KERNEL, read at every call, selects the path: "scalar" the scalar
 * kernel, "sse4", "avx2" or "avx512" at most that instruction set; unset (or any other value) the best available
 * (docs/architecture.md, "The vector batch kernel").
 * ------------------------------------------------------------------------------------------------------- */
typedef struct epc_batch {
    int64_t struct_size; /* sizeof(epc_batch) */
    int64_t count;       /* number of contacts, ≥ 0 */
    const double* overlap;
    int64_t overlap_stride;
    const double* effective_radius;
    int64_t effective_radius_stride;
    const double* effective_mass; /* kg, > 0: EPC_EFFECT_DAMPING only; may be NULL otherwise */
    int64_t effective_mass_stride;
    double* state; /* in/out; may be NULL only for laws with state size 0 */
    int64_t state_slot_stride;
    int64_t state_contact_stride;
    double* force; /* out, required: the total normal force (elastic–plastic + damping); ≥ 0 except for a law with
                      damping and limit_damping = 0, whose dashpot may pull while the contact opens, `luding`
                      with a cohesion stiffness, and EPC_EFFECT_ADHESION */
    int64_t force_stride;
    double* stiffness; /* out, NULL = skip: dF/dδ of the normal law */
    int64_t stiffness_stride;
    double* contact_radius; /* out, NULL = skip */
    int64_t contact_radius_stride;
    int32_t* branch; /* out, NULL = skip */
    int64_t branch_stride;
    /* Effect inputs and outputs: required for the effects the law was created with, ignored otherwise.
     * Vectors are 3 consecutive doubles (x, y, z) per contact; their stride is between contacts (3 if packed). */
    const double* overlap_rate; /* dδ/dt, m/s (> 0 approaching): EPC_EFFECT_DAMPING */
    int64_t overlap_rate_stride;
    const double* normal; /* unit contact normal, from body 1 towards body 2: TANGENTIAL, ROLLING */
    int64_t normal_stride;
    const double* tangential_increment; /* relative tangential displacement of body 1's contact point against
                                           body 2's over the step, m: EPC_EFFECT_TANGENTIAL */
    int64_t tangential_increment_stride;
    const double* rotation_increment; /* relative rolling rotation of body 1 against body 2 over the step, rad:
                                         EPC_EFFECT_ROLLING */
    int64_t rotation_increment_stride;
    double* tangential_force; /* out: tangential force on body 1, N (TANGENTIAL) */
    int64_t tangential_force_stride;
    double* rolling_torque; /* out: rolling-resistance torque on body 1, N m (ROLLING) */
    int64_t rolling_torque_stride;
} epc_batch;

/* Fills *batch with struct_size, count = 0, all pointers NULL, unit strides (3 for vectors), SoA state strides
 * unset (0). */
EPC_API int32_t epc_batch_init(epc_batch* batch);
EPC_API int32_t epc_batch_update(const epc_law* law, const epc_batch* batch);

/* ---------------------------------------------------------------------------------------------------------
 * A normal impact integrated with velocity Verlet (the same integrator the CLI and the bindings use).
 * Two bodies approach at impact_velocity (m/s, > 0); the contact starts at overlap 0 and ends when the force is
 * zero and the bodies separate. time_step = 0 chooses dt = min(t_H, π √(m* / k)) / 2000, with t_H the Hertz contact
 * duration 2.868 (m*² / (R* E*² v))^{1/5} at the impact velocity and k the law's stiffness at the Hertz maximum
 * overlap (a law much stiffer than Hertz stays resolved); else give dt > 0, at least the shorter of those two
 * times / 10^6 (a finer step fails EPC_ERR_INVALID_ARGUMENT). Fails EPC_ERR_NO_CONVERGENCE if the contact has not
 * ended within 100 times the longer of those two times, or 10^7 steps: no call runs for more than about a second.
 * With EPC_EFFECT_ADHESION, bodies that move apart and approach again while still in contact are stuck:
 * restitution 0; dt is then also at most π √(m* / k_w) / 2000, k_w the elastic stiffness at twice the JKR overlap
 * scale (adhesion pulls a slow impact that deep), and a step over which the force changes
 * by more than 1e-5 m* v / dt (the jumps where the adhesive contact forms and ends) is taken again in halves
 * (docs/physics.md, impact): `steps` counts every update.
 * Inputs are within the magnitude bounds of docs/bad_input.md (impact_velocity <= 1e6 m/s, ...).
 * ------------------------------------------------------------------------------------------------------- */
typedef struct epc_impact_result {
    int64_t struct_size;
    double restitution;  /* rebound / impact normal relative velocity */
    double max_overlap;  /* m */
    double max_force;    /* N */
    double contact_time; /* s */
    double time_step;    /* s, the dt used */
    int64_t steps;
} epc_impact_result;
EPC_API int32_t epc_normal_impact(const epc_law* law, double effective_radius, double effective_mass,
                                  double impact_velocity, double time_step, epc_impact_result* result);

/* ---------------------------------------------------------------------------------------------------------
 * A DEM time step for the law (docs/physics.md "Time step"). The law knows E and ν of its bodies but not their
 * density nor the particles' size: give the radius and density of the smallest particle that meets this law and
 * the largest normal impact velocity expected. Both bodies of a sphere pair are taken as that particle (R* = R/2,
 * m* = m/2: the shortest contact, since the times grow with R); against a rigid flat R* = R, m* = m.
 *   rayleigh_time: T_R = π R √(ρ/G) / (0.1631 ν + 0.8766), G = E/(2(1+ν)) (Li, Xu & Thornton 2005), the smaller of
 *     the deformable bodies';
 *   hertz_contact_time: t_H = 2.868 (m*² / (R* E*² v))^{1/5} with the law's E* (Johnson 1985, Sect. 11.4);
 *   stiffness_time: π √(m* / k_max), the half period of a spring as stiff as the law's stiffest point on the impact
 *     (k_max = its stiffness at δ_max, loading or the first step of unloading), δ_max from the energy balance
 *     ½ m* v² = ∫₀^δmax F dδ along the law's virgin loading curve (the normal law only: effects are not counted);
 *   contact_time: the law's criterion, hertz_contact_time if the law is still elastic (Hertz) at δ_max, else
 *     stiffness_time;
 *   time_step: the suggested step min(0.2 T_R, contact_time / 50): the safety factor 0.2 on the Rayleigh time and
 *     at least 50 steps per contact.
 * Fails EPC_ERR_INVALID_ARGUMENT for a radius, density or velocity that is not finite > 0 or outside the magnitude
 * bounds (docs/bad_input.md; the particle's mass <= 1e30 kg), EPC_ERR_OVERLAP_RANGE if the law's loading curve
 * cannot absorb the impact before its largest accepted overlap (epc_law_scales.max_overlap).
 * ------------------------------------------------------------------------------------------------------- */
typedef struct epc_time_step {
    int64_t struct_size;       /* sizeof(epc_time_step) */
    double rayleigh_time;      /* s */
    double hertz_contact_time; /* s */
    double stiffness_time;     /* s */
    double contact_time;       /* s */
    double max_overlap;        /* δ_max, m */
    double effective_radius;   /* R* used, m */
    double effective_mass;     /* m* used, kg */
    double time_step;          /* s */
} epc_time_step;
EPC_API int32_t epc_law_time_step(const epc_law* law, double radius, double density, double impact_velocity,
                                  epc_time_step* result);

/* ---------------------------------------------------------------------------------------------------------
 * Scene files (JSON, README "Scene files"): materials, which pairs interact, and per pair the normal law and its
 * effects. Loading validates everything and creates every pair's law; errors name the key path
 * ("interactions[1].effects.tangential.friction_coefficient = -1: ..."). A scene is immutable once loaded and
 * may be shared by threads; the laws it hands out belong to it (do not destroy them) and live as long as it.
 * ------------------------------------------------------------------------------------------------------- */
typedef struct epc_scene epc_scene;
EPC_API int32_t epc_scene_load_file(const char* path, epc_scene** scene);
EPC_API int32_t epc_scene_load_string(const char* json, epc_scene** scene);
EPC_API void epc_scene_destroy(epc_scene** scene); /* sets *scene = NULL; NULL-safe */
EPC_API int32_t epc_scene_material_count(const epc_scene* scene, int32_t* count);
/* Material `index`: its name (static while the scene lives), properties, density (0 if not given) and whether it is
 * a rigid flat (1) or a deformable sphere material (0). Any output pointer may be NULL. */
EPC_API int32_t epc_scene_material_get(const epc_scene* scene, int32_t index, const char** name,
                                       epc_material* material, double* density, int32_t* rigid_flat);
/* The law between two materials (either order); *law = NULL (and EPC_OK) if the scene says they do not interact.
 * For a sphere material against a rigid flat the law is the sphere's law against the flat. */
EPC_API int32_t epc_scene_law(const epc_scene* scene, const char* material1, const char* material2,
                              const epc_law** law);

/* ---------------------------------------------------------------------------------------------------------
 * Function table for dlopen users: resolve the one symbol `epc_get_api`, ask for the ABI version you were
 * compiled against, and call everything through the table. The table is append-only: entries are only ever
 * added at the end, each group marked with the library version that added it, so a table of a newer library
 * serves older callers of the same ABI. The library serves exactly the ABI versions it keeps a table for (this
 * one: EPC_ABI_VERSION only); asking for any other returns EPC_ERR_ABI_VERSION and sets *table = NULL.
 * ------------------------------------------------------------------------------------------------------- */
typedef struct epc_api {
    int64_t struct_size; /* sizeof the table as this library built it: entries past your sizeof are newer */
    int32_t abi_version;
    int32_t version;
    /* since 0.1.0 */
    int32_t (*version_number)(void);
    const char* (*version_string)(void);
    int32_t (*abi_version_number)(void);
    const char* (*status_string)(int32_t);
    const char* (*last_error)(void);
    int32_t (*law_config_init)(epc_law_config*);
    int32_t (*law_create)(const epc_law_config*, epc_law**);
    void (*law_destroy)(epc_law**);
    int32_t (*law_id)(const epc_law*, int32_t*);
    int32_t (*law_state_size)(const epc_law*, int64_t*);
    int32_t (*law_state_slot_name)(const epc_law*, int64_t, const char**);
    int32_t (*law_scales_get)(const epc_law*, double, epc_law_scales*);
    int32_t (*law_count)(void);
    int32_t (*law_info_get)(int32_t, epc_law_info*);
    int32_t (*law_from_name)(const char*, int32_t*);
    int32_t (*law_parameter_name)(int32_t, int32_t, const char**);
    int32_t (*effective_radius)(double, double, double*);
    int32_t (*effective_mass)(double, double, double*);
    int32_t (*contact_create)(const epc_law*, double, double, epc_contact**);
    void (*contact_destroy)(epc_contact**);
    int32_t (*contact_update)(epc_contact*, double, double*, double*, double*);
    int32_t (*contact_branch)(const epc_contact*, int32_t*);
    int32_t (*contact_reset)(epc_contact*);
    int32_t (*contact_get_state)(const epc_contact*, double*, int64_t);
    int32_t (*contact_set_state)(epc_contact*, const double*, int64_t);
    int32_t (*batch_init)(epc_batch*);
    int32_t (*batch_update)(const epc_law*, const epc_batch*);
    int32_t (*normal_impact)(const epc_law*, double, double, double, double, epc_impact_result*);
    int32_t (*law_state_slot_swap_sign)(const epc_law*, int64_t, int32_t*);
    int32_t (*law_effects)(const epc_law*, int32_t*);
    int32_t (*contact_update_effects)(epc_contact*, const epc_contact_input*, epc_contact_output*);
    int32_t (*scene_load_file)(const char*, epc_scene**);
    int32_t (*scene_load_string)(const char*, epc_scene**);
    void (*scene_destroy)(epc_scene**);
    int32_t (*scene_material_count)(const epc_scene*, int32_t*);
    int32_t (*scene_material_get)(const epc_scene*, int32_t, const char**, epc_material*, double*, int32_t*);
    int32_t (*scene_law)(const epc_scene*, const char*, const char*, const epc_law**);
    /* since 0.2.0 */
    int32_t (*law_parameter_count)(int32_t, int32_t*);
    int32_t (*law_parameter_info_get)(int32_t, int32_t, epc_law_parameter_info*);
    int32_t (*law_parameter_index)(int32_t, const char*, int32_t*);
    int32_t (*law_config_set_parameter)(epc_law_config*, const char*, double);
    int32_t (*law_time_step)(const epc_law*, double, double, double, epc_time_step*);
    int32_t (*law_config_init_v2)(epc_law_config*);
    int32_t (*law_state_layout_version)(const epc_law*, int32_t*);
    /* since 0.3.0 */
    int32_t (*law_config_init_v3)(epc_law_config*);
    /* new entries go here, below a comment naming the version that adds them */
} epc_api;

EPC_API int32_t epc_get_api(int32_t abi_version, const epc_api** table);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* EPCONTACT_EPCONTACT_H */
