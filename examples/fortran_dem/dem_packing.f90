! The initial packing, the same on every compiler: integer arithmetic picks the radii (no random numbers).
! Sites form square layers 2 R_max apart, odd layers over the hollows of the layer below (FCC stacking). Each
! sphere is then dropped straight down its site's vertical line, in site order, until it touches the bottom or an
! already placed sphere (a deterministic "die filling": no rolling, so the bed touches from bottom to top but is
! not yet in equilibrium; the first steps of compaction settle it). All spheres start at rest.
module dem_packing
    use dem_parameters
    implicit none
contains

    subroutine build_packing(n, x, y, z, radius, mass)
        integer, intent(out) :: n
        real(dp), intent(out) :: x(max_particles), y(max_particles), z(max_particles)
        real(dp), intent(out) :: radius(max_particles), mass(max_particles)
        integer :: layer, row, column, sites, spread, j
        real(dp) :: offset, horizontal, reach, resting
        n = 0
        do layer = 0, layers - 1
            if (mod(layer, 2) == 0) then
                sites = sites_per_row
                offset = radius_max
            else
                sites = sites_per_row - 1
                offset = 2 * radius_max
            end if
            do row = 0, sites - 1
                do column = 0, sites - 1
                    n = n + 1
                    x(n) = offset + 2 * radius_max * real(column, dp)
                    y(n) = offset + 2 * radius_max * real(row, dp)
                    ! A deterministic spread of radii: (37 n + 11) mod 97 runs through 0..96 in a scrambled order.
                    spread = mod(37 * n + 11, 97)
                    radius(n) = radius_min + (radius_max - radius_min) * (real(spread, dp) / 96.0_dp)
                    mass(n) = density * (4.0_dp / 3.0_dp) * pi * (radius(n) * radius(n) * radius(n))
                    ! Drop: the lowest height at which it touches the bottom or a sphere below it.
                    z(n) = radius(n)
                    do j = 1, n - 1
                        horizontal = (x(n) - x(j)) * (x(n) - x(j)) + (y(n) - y(j)) * (y(n) - y(j))
                        reach = (radius(n) + radius(j)) * (radius(n) + radius(j))
                        if (horizontal < reach) then
                            resting = z(j) + sqrt(reach - horizontal)
                            if (resting > z(n)) z(n) = resting
                        end if
                    end do
                end do
            end do
        end do
    end subroutine build_packing

end module dem_packing
