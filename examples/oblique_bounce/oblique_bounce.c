/* A ball bouncing obliquely on a plate, driven entirely by a scene file through the C ABI.
 *
 *   oblique_bounce SCENE.json BALL PLATE RADIUS_M NORMAL_SPEED TANGENTIAL_SPEED
 *
 * The ball (material BALL of the scene) hits the plate z = 0 with velocity (TANGENTIAL_SPEED, 0, -NORMAL_SPEED)
 * and no spin. Prints one CSV line: normal_in,tangential_in,normal_out,tangential_out,spin_out,contact_steps
 * (spin_out is ω_y in rad/s; ω_y R = v_x means rolling). Integration: velocity Verlet with dt = t_Hertz / 2000. */
#include <epcontact/epcontact.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fail(const char* what) {
    fprintf(stderr, "oblique_bounce: %s: %s\n", what, epc_last_error());
    return 1;
}

/* Contact of the ball (centre height z) with the plate: forces and torque on the ball. */
typedef struct { double force[3], torque[3]; } wrench;

static int contact_wrench(epc_contact* contact, double radius, const double v[3], const double w[3], double z,
                          double dt, wrench* out) {
    epc_contact_input in = {0};
    epc_contact_output res = {0};
    double lever = radius - 0.5 * (radius - z); /* centre to contact point, along the normal */
    in.struct_size = sizeof in;
    res.struct_size = sizeof res;
    in.overlap = radius - z;
    in.overlap_rate = -v[2];
    in.normal[2] = -1.0; /* from the ball towards the plate */
    /* contact-point velocity v + ω × r_c with r_c = (0, 0, -lever), times dt */
    in.tangential_increment[0] = (v[0] - w[1] * lever) * dt;
    in.tangential_increment[1] = (v[1] + w[0] * lever) * dt;
    in.rotation_increment[0] = w[0] * dt;
    in.rotation_increment[1] = w[1] * dt;
    in.rotation_increment[2] = w[2] * dt;
    if (epc_contact_update_effects(contact, &in, &res) != EPC_OK) return -1;
    out->force[0] = res.tangential_force[0];
    out->force[1] = res.tangential_force[1];
    out->force[2] = res.force + res.tangential_force[2];
    /* torque r_c × F_t + rolling torque, r_c = (0, 0, -lever) */
    out->torque[0] = lever * res.tangential_force[1] + res.rolling_torque[0];
    out->torque[1] = -lever * res.tangential_force[0] + res.rolling_torque[1];
    out->torque[2] = res.rolling_torque[2];
    return res.branch == EPC_BRANCH_SEPARATED ? 0 : 1;
}

int main(int argc, char** argv) {
    epc_scene* scene = NULL;
    const epc_law* law = NULL;
    epc_contact* contact = NULL;
    epc_material ball;
    double density = 0, radius, vn, vt, v[3], w[3] = {0, 0, 0}, z, mass, inertia, dt;
    int32_t count = 0, i, found = 0, touching = 0;
    long steps = 0, contact_steps = 0;
    wrench f = {{0, 0, 0}, {0, 0, 0}};
    if (argc != 7) {
        fprintf(stderr, "usage: oblique_bounce SCENE BALL PLATE RADIUS_M NORMAL_SPEED TANGENTIAL_SPEED\n");
        return 2;
    }
    radius = atof(argv[4]);
    vn = atof(argv[5]);
    vt = atof(argv[6]);
    if (epc_scene_load_file(argv[1], &scene) != EPC_OK) return fail("scene");
    if (epc_scene_law(scene, argv[2], argv[3], &law) != EPC_OK) return fail("law");
    if (!law) {
        fprintf(stderr, "oblique_bounce: the scene says %s and %s do not interact\n", argv[2], argv[3]);
        return 1;
    }
    epc_scene_material_count(scene, &count);
    for (i = 0; i < count; ++i) {
        const char* name;
        epc_scene_material_get(scene, i, &name, &ball, &density, NULL);
        if (strcmp(name, argv[2]) == 0) { found = 1; break; }
    }
    if (!found || density <= 0) {
        fprintf(stderr, "oblique_bounce: material %s needs a density in the scene\n", argv[2]);
        return 1;
    }
    mass = density * 4.0 / 3.0 * M_PI * radius * radius * radius;
    inertia = 0.4 * mass * radius * radius;
    {
        epc_law_scales s = {0};
        s.struct_size = sizeof s;
        if (epc_law_scales_get(law, radius, &s) != EPC_OK) return fail("scales");
        dt = 2.868 * pow(mass * mass / (radius * s.effective_modulus * s.effective_modulus * vn), 0.2) / 2000.0;
    }
    if (epc_contact_create(law, radius, mass, &contact) != EPC_OK) return fail("contact");
    v[0] = vt, v[1] = 0, v[2] = -vn;
    z = radius + 2 * vn * dt; /* two steps above the plate */
    for (steps = 0; steps < 10000000; ++steps) {
        int k, in_contact;
        for (k = 0; k < 3; ++k) v[k] += 0.5 * dt * f.force[k] / mass, w[k] += 0.5 * dt * f.torque[k] / inertia;
        z += dt * v[2];
        in_contact = contact_wrench(contact, radius, v, w, z, dt, &f);
        if (in_contact < 0) return fail("update");
        for (k = 0; k < 3; ++k) v[k] += 0.5 * dt * f.force[k] / mass, w[k] += 0.5 * dt * f.torque[k] / inertia;
        contact_steps += in_contact;
        touching = touching || in_contact;
        if (touching && !in_contact && v[2] > 0) break;
    }
    printf("normal_in,tangential_in,normal_out,tangential_out,spin_out,contact_steps\n");
    printf("%.17g,%.17g,%.17g,%.17g,%.17g,%ld\n", vn, vt, v[2], v[0], w[1], contact_steps);
    epc_contact_destroy(&contact);
    epc_scene_destroy(&scene);
    return 0;
}
