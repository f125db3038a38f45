! Uniaxial die compaction of elastic-plastic spheres (a tableting-like scene), the way a legacy DEM code is
! written: fixed-size arrays owned by the main program, subroutines, an explicit time loop. The contact law is
! chosen by name and evaluated through the BATCHED call of epcontact on the arrays the code owns.
!
!   die_compaction [output.csv [law]]        defaults: punch_curve_fortran.csv, thornton
!
! Writes the punch force-displacement curve as CSV. die_compaction.c is the same scene in C: same algorithm,
! same order of operations; the two curves agree to the last bit (see README.md).
program die_compaction
    use epcontact
    use dem_parameters
    use dem_packing
    use dem_contacts
    use dem_integrate
    implicit none
    ! Spheres
    integer :: n
    real(dp) :: x(max_particles), y(max_particles), z(max_particles), radius(max_particles), mass(max_particles)
    real(dp) :: vx(max_particles), vy(max_particles), vz(max_particles)
    real(dp) :: fx(max_particles), fy(max_particles), fz(max_particles)
    real(dp) :: x0(max_particles), y0(max_particles), z0(max_particles)
    ! Pair list with history
    integer :: npair, pair_i(max_pairs), pair_j(max_pairs)
    real(dp) :: pair_radius(max_pairs), pair_state(max_pairs, max_slots)
    real(dp) :: pair_overlap(max_pairs), pair_distance(max_pairs), pair_force(max_pairs)
    ! Sphere-wall contacts
    real(dp) :: wall_radius(nwall * max_particles), wall_state(nwall * max_particles, max_slots)
    real(dp) :: wall_overlap(nwall * max_particles), wall_force(nwall * max_particles)
    ! Laws and the punch
    type(law_handle) :: pair_law, wall_law
    type(epc_material) :: powder
    character(len=256) :: output_path
    character(len=64) :: law_name
    integer :: nslot, step, rebuilds, unit, i
    real(dp) :: z_punch, z_start, z_bottom, punch_force, bottom_force, max_punch_force, time
    real(dp) :: max_pair_overlap, max_wall_overlap

    output_path = "punch_curve_fortran.csv"
    law_name = "thornton"
    if (command_argument_count() >= 1) call get_command_argument(1, output_path)
    if (command_argument_count() >= 2) call get_command_argument(2, law_name)

    ! Two laws: sphere-sphere, and sphere on a rigid flat (the die walls and punches, R* = R_i).
    powder = epc_material(youngs_modulus, poisson_ratio, yield_stress)
    call pair_law%create(trim(law_name), powder, second_body=int(EPC_BODY_SPHERE), material2=powder)
    call wall_law%create(trim(law_name), powder, second_body=int(EPC_BODY_RIGID_FLAT))
    nslot = pair_law%state_size()
    if (nslot > max_slots) error stop "die_compaction: the law keeps more state than max_slots"

    call build_packing(n, x, y, z, radius, mass)
    vx(1:n) = 0
    vy(1:n) = 0
    vz(1:n) = 0
    wall_state = 0 ! all-zero state is a fresh contact for every law
    npair = 0
    call build_pair_list(n, x, y, z, radius, npair, pair_i, pair_j, pair_radius, pair_state, nslot)
    x0(1:n) = x(1:n)
    y0(1:n) = y(1:n)
    z0(1:n) = z(1:n)
    rebuilds = 1

    ! The punch starts touching the highest sphere.
    z_start = 0
    do i = 1, n
        if (z(i) + radius(i) > z_start) z_start = z(i) + radius(i)
    end do
    z_bottom = z_start - punch_speed * time_step * real(steps_down, dp)

    open (newunit=unit, file=trim(output_path), status="replace", action="write")
    write (unit, '(a)') "step,time_s,punch_displacement_m,punch_force_N,bottom_force_N,kinetic_energy_J"
    max_punch_force = 0
    max_pair_overlap = 0
    max_wall_overlap = 0
    do step = 0, steps_down + steps_up
        if (step <= steps_down) then
            z_punch = z_start - punch_speed * time_step * real(step, dp)
        else
            z_punch = z_bottom + punch_speed * time_step * real(step - steps_down, dp)
        end if
        if (max_displacement_squared(n, x, y, z, x0, y0, z0) > 0.25_dp * skin * skin) then
            call build_pair_list(n, x, y, z, radius, npair, pair_i, pair_j, pair_radius, pair_state, nslot)
            x0(1:n) = x(1:n)
            y0(1:n) = y(1:n)
            z0(1:n) = z(1:n)
            rebuilds = rebuilds + 1
        end if
        fx(1:n) = 0
        fy(1:n) = 0
        fz(1:n) = 0
        call pair_forces(pair_law, n, x, y, z, radius, npair, pair_i, pair_j, pair_radius, pair_state, &
                         pair_overlap, pair_distance, pair_force, fx, fy, fz)
        call wall_forces(wall_law, n, x, y, z, radius, z_punch, wall_radius, wall_state, wall_overlap, wall_force, &
                         fx, fy, fz, punch_force, bottom_force)
        if (punch_force > max_punch_force) max_punch_force = punch_force
        if (mod(step, output_every) == 0) then
            time = time_step * real(step, dp)
            write (unit, '(i0, 5(",", es24.16e3))') step, time, z_start - z_punch, punch_force, bottom_force, &
                kinetic_energy(n, mass, vx, vy, vz)
            max_pair_overlap = max(max_pair_overlap, largest_relative_overlap(npair, pair_overlap, pair_radius))
            max_wall_overlap = max(max_wall_overlap, largest_relative_overlap(nwall * n, wall_overlap, wall_radius))
        end if
        call advance(n, mass, fx, fy, fz, vx, vy, vz, x, y, z)
    end do
    close (unit)

    write (*, '(a, i0, a, a)') "die_compaction (Fortran): ", n, " spheres, law ", trim(law_name)
    write (*, '(a, i0, a, i0, a)') "  ", steps_down + steps_up + 1, " steps, ", rebuilds, " pair-list builds"
    write (*, '(a, es12.5, a)') "  max punch force ", max_punch_force, " N"
    write (*, '(a, es12.5, a, es12.5, a)') "  final displacement ", z_start - z_punch, " m, final punch force ", &
        punch_force, " N"
    write (*, '(a, f6.4, a, f6.4)') "  largest overlap / R*: sphere pairs ", max_pair_overlap, ", walls ", &
        max_wall_overlap
    ! The FEM reference is one sphere on a rigid flat. A pair of spheres of one material has E* = E/(2(1 - nu^2)), half
    ! the flat's, so delta_y/R* is 4 times the flat's (delta_y = R* (pi p_y / (2 E*))^2): at the same delta/delta_y the
    ! FEM sphere's delta/R is the pair's delta/R* over 4. A wall contact is the FEM problem itself.
    write (*, '(a, f6.4, a, f6.4)') "  as the FEM's sphere on a flat, delta/R: sphere pairs ", 0.25_dp * max_pair_overlap, &
        ", walls ", max_wall_overlap
    write (*, '(a, a)') "  curve written to ", trim(output_path)
    call pair_law%destroy()
    call wall_law%destroy()
end program die_compaction
