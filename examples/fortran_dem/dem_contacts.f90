! Contacts: the neighbour (pair) list with its per-pair history, and the forces of pairs and walls.
!
! The pair list holds every pair (i < j) closer than R_i + R_j + skin, in the order i = 1..n, j = i+1..n. Each pair
! carries its law state (for Thornton: max overlap and max force) in pair_state(max_pairs, nslot), structure of
! arrays. When the list is rebuilt, a pair that is still listed keeps its history (found by (i, j) in the old list,
! which has the same order, so one forward sweep finds them all); a pair that left the list lost contact by more
! than the skin and starts fresh if it comes back. Wall contacts (sphere i, wall w) keep their state for the
! whole run in wall_state(nwall * max_particles, nslot), index (w - 1) * n + i.
module dem_contacts
    use epcontact
    use dem_parameters
    implicit none
    integer, parameter :: max_slots = 8 ! room for the state of any law (Thornton keeps 2)
contains

    subroutine build_pair_list(n, x, y, z, radius, npair, pair_i, pair_j, pair_radius, pair_state, nslot)
        integer, intent(in) :: n, nslot
        real(dp), intent(in) :: x(max_particles), y(max_particles), z(max_particles), radius(max_particles)
        integer, intent(inout) :: npair, pair_i(max_pairs), pair_j(max_pairs)
        real(dp), intent(inout) :: pair_radius(max_pairs), pair_state(max_pairs, max_slots)
        ! The previous list, kept in static storage (saved: too large for the stack, and reused every rebuild).
        integer, save :: old_i(max_pairs), old_j(max_pairs)
        real(dp), save :: old_state(max_pairs, max_slots)
        integer :: old_npair, i, j, old, slot
        real(dp) :: dx, dy, dz, cutoff
        old_npair = npair
        old_i(1:npair) = pair_i(1:npair)
        old_j(1:npair) = pair_j(1:npair)
        old_state(1:npair, 1:nslot) = pair_state(1:npair, 1:nslot)
        npair = 0
        old = 1
        do i = 1, n - 1
            do j = i + 1, n
                dx = x(j) - x(i)
                dy = y(j) - y(i)
                dz = z(j) - z(i)
                cutoff = radius(i) + radius(j) + skin
                if (dx * dx + dy * dy + dz * dz < cutoff * cutoff) then
                    npair = npair + 1
                    if (npair > max_pairs) error stop "build_pair_list: more pairs than max_pairs"
                    pair_i(npair) = i
                    pair_j(npair) = j
                    pair_radius(npair) = radius(i) * radius(j) / (radius(i) + radius(j)) ! R*
                    do slot = 1, nslot
                        pair_state(npair, slot) = 0 ! a fresh contact for every law
                    end do
                    ! Old pairs before (i, j) are gone; an old (i, j) hands over its history.
                    do while (old <= old_npair)
                        if (old_i(old) > i .or. (old_i(old) == i .and. old_j(old) >= j)) exit
                        old = old + 1
                    end do
                    if (old <= old_npair) then
                        if (old_i(old) == i .and. old_j(old) == j) then
                            do slot = 1, nslot
                                pair_state(npair, slot) = old_state(old, slot)
                            end do
                        end if
                    end if
                end if
            end do
        end do
    end subroutine build_pair_list

    ! Pair forces through ONE batched call of the law over the host's arrays; adds them to fx, fy, fz.
    subroutine pair_forces(law, n, x, y, z, radius, npair, pair_i, pair_j, pair_radius, pair_state, &
                           pair_overlap, pair_distance, pair_force, fx, fy, fz)
        type(law_handle), intent(in) :: law
        integer, intent(in) :: n, npair, pair_i(max_pairs), pair_j(max_pairs)
        real(dp), intent(in) :: x(max_particles), y(max_particles), z(max_particles), radius(max_particles)
        real(dp), intent(in) :: pair_radius(max_pairs)
        real(dp), intent(inout) :: pair_state(max_pairs, max_slots)
        real(dp), intent(out) :: pair_overlap(max_pairs), pair_distance(max_pairs), pair_force(max_pairs)
        real(dp), intent(inout) :: fx(max_particles), fy(max_particles), fz(max_particles)
        integer :: k, i, j
        real(dp) :: dx, dy, dz, f
        if (n < 2) return
        do k = 1, npair
            i = pair_i(k)
            j = pair_j(k)
            dx = x(j) - x(i)
            dy = y(j) - y(i)
            dz = z(j) - z(i)
            pair_distance(k) = sqrt(dx * dx + dy * dy + dz * dz)
            pair_overlap(k) = radius(i) + radius(j) - pair_distance(k) ! < 0: apart, force 0, history kept
        end do
        call law%batch_update(npair, pair_overlap, pair_radius, pair_state, pair_force, state_slot_stride=max_pairs)
        do k = 1, npair
            if (pair_force(k) > 0) then
                i = pair_i(k)
                j = pair_j(k)
                f = pair_force(k) / pair_distance(k) ! force along the unit normal (x_j - x_i)/d
                dx = x(j) - x(i)
                dy = y(j) - y(i)
                dz = z(j) - z(i)
                fx(i) = fx(i) - f * dx
                fy(i) = fy(i) - f * dy
                fz(i) = fz(i) - f * dz
                fx(j) = fx(j) + f * dx
                fy(j) = fy(j) + f * dy
                fz(j) = fz(j) + f * dz
            end if
        end do
    end subroutine pair_forces

    ! Forces of the six rigid flats (R* = R_i) through one batched call; returns the punch and bottom forces.
    subroutine wall_forces(law, n, x, y, z, radius, z_punch, wall_radius, wall_state, wall_overlap, wall_force, &
                           fx, fy, fz, punch_force, bottom_force)
        type(law_handle), intent(in) :: law
        integer, intent(in) :: n
        real(dp), intent(in) :: x(max_particles), y(max_particles), z(max_particles), radius(max_particles), z_punch
        real(dp), intent(inout) :: wall_radius(nwall * max_particles), wall_state(nwall * max_particles, max_slots)
        real(dp), intent(out) :: wall_overlap(nwall * max_particles), wall_force(nwall * max_particles)
        real(dp), intent(inout) :: fx(max_particles), fy(max_particles), fz(max_particles)
        real(dp), intent(out) :: punch_force, bottom_force
        integer :: i
        do i = 1, n
            wall_overlap(i) = radius(i) - x(i)                           ! x = 0
            wall_overlap(n + i) = radius(i) - (die_width - x(i))         ! x = L
            wall_overlap(2 * n + i) = radius(i) - y(i)                   ! y = 0
            wall_overlap(3 * n + i) = radius(i) - (die_width - y(i))     ! y = L
            wall_overlap(4 * n + i) = radius(i) - z(i)                   ! bottom punch, z = 0
            wall_overlap(5 * n + i) = radius(i) - (z_punch - z(i))       ! top punch
            wall_radius(i) = radius(i)
            wall_radius(n + i) = radius(i)
            wall_radius(2 * n + i) = radius(i)
            wall_radius(3 * n + i) = radius(i)
            wall_radius(4 * n + i) = radius(i)
            wall_radius(5 * n + i) = radius(i)
        end do
        call law%batch_update(nwall * n, wall_overlap, wall_radius, wall_state, wall_force, &
                              state_slot_stride=nwall * max_particles)
        punch_force = 0
        bottom_force = 0
        do i = 1, n
            fx(i) = fx(i) + wall_force(i)
            fx(i) = fx(i) - wall_force(n + i)
            fy(i) = fy(i) + wall_force(2 * n + i)
            fy(i) = fy(i) - wall_force(3 * n + i)
            fz(i) = fz(i) + wall_force(4 * n + i)
            fz(i) = fz(i) - wall_force(5 * n + i)
            bottom_force = bottom_force + wall_force(4 * n + i)
            punch_force = punch_force + wall_force(5 * n + i)
        end do
    end subroutine wall_forces

    ! Largest overlap / R* over `count` contacts (0 if none touches): how far the run pushes the law.
    real(dp) function largest_relative_overlap(count, overlap, effective_radius)
        integer, intent(in) :: count
        real(dp), intent(in) :: overlap(*), effective_radius(*)
        integer :: k
        largest_relative_overlap = 0
        do k = 1, count
            if (overlap(k) / effective_radius(k) > largest_relative_overlap) &
                largest_relative_overlap = overlap(k) / effective_radius(k)
        end do
    end function largest_relative_overlap

end module dem_contacts
