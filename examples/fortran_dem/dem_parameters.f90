! Every number of the die-compaction scene, in one place (die_compaction.c repeats them: keep both in step).
! Units SI. Materials are MCC-like illustrative values, not a calibration:
!   microcrystalline cellulose particles: E ~ 8 GPa, nu ~ 0.3, sigma_y ~ 60 MPa, true density ~ 1500 kg/m^3.
module dem_parameters
    use epcontact, only: epc_real
    implicit none
    integer, parameter :: dp = epc_real
    real(dp), parameter :: pi = 3.14159265358979323846_dp

    ! --- array sizes (fixed, legacy style) ---
    integer, parameter :: max_particles = 400
    integer, parameter :: max_pairs = 8000
    integer, parameter :: nwall = 6          ! x = 0, x = L, y = 0, y = L, bottom z = 0, punch z = z_punch

    ! --- packing: square layers of spheres stacked in the hollows of the layer below (FCC (100) stacking) ---
    integer, parameter :: sites_per_row = 6  ! even layers 6 x 6 spheres, odd layers 5 x 5
    integer, parameter :: layers = 10        ! 5 * 36 + 5 * 25 = 305 spheres
    real(dp), parameter :: radius_max = 1.0e-3_dp, radius_min = 0.8e-3_dp ! deterministic spread between them
    real(dp), parameter :: die_width = 2 * sites_per_row * radius_max      ! square die, 12 mm

    ! --- material (spheres); the die walls and punches are rigid flats ---
    real(dp), parameter :: youngs_modulus = 8.0e9_dp
    real(dp), parameter :: poisson_ratio = 0.3_dp
    real(dp), parameter :: yield_stress = 60.0e6_dp
    real(dp), parameter :: density = 1500.0_dp

    ! --- time stepping ---
    ! Stability: the stiffest contact is a sphere on a wall unloading from delta = 0.1 R (the largest wall overlap
    ! of this run): k = 2 E*_wall a = 2 E*_wall R sqrt(0.1) = 5.6e6 N/m for R = 1 mm. The lightest sphere
    ! (R = 0.8 mm) has 3.2e-6 kg, so omega = sqrt(k/m) = 1.3e6 1/s for one contact and 4.6e6 1/s with 12 such
    ! contacts. Symplectic Euler is stable for dt < 2/omega = 4.4e-7 s; dt = 1e-7 s keeps a factor of 4 on that
    ! bound (48 steps per single-contact period). The damping term adds c dt = 1e-3, far below its limit of 2.
    real(dp), parameter :: time_step = 1.0e-7_dp
    ! Punch: down at constant speed for steps_down steps, then back up at the same speed for steps_up steps.
    real(dp), parameter :: punch_speed = 0.5_dp                   ! m/s, the range of a tablet press
    integer, parameter :: steps_down = 70000                      ! stroke = speed * dt * steps = 3.5 mm
    integer, parameter :: steps_up = 6000                         ! retraction 0.3 mm
    ! Global viscous damping F = -c m v, needed: frictionless spheres rearrange and rattle, and without it the
    ! bed would not follow the punch quasi-statically. c = 1e4 1/s damps a rattle within 0.1 ms; its price is a
    ! drag of about c M v/2 = 3.5 N on the moving bed (M = 1.4 g, mean speed v/2), the punch force while the bed is
    ! only pushed along, and small against the compaction force (hundreds of N). Top and bottom punch forces agree
    ! within about 7 % once the force exceeds a quarter of its maximum: the result is close to quasi-static.
    real(dp), parameter :: damping_rate = 1.0e4_dp
    ! Neighbour list: pairs closer than R_i + R_j + skin; rebuilt when a sphere has moved skin/2.
    real(dp), parameter :: skin = 0.1_dp * radius_max
    integer, parameter :: output_every = 50                       ! CSV row every 50 steps (2.5 um)
end module dem_parameters
