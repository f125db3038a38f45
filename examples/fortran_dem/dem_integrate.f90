! Time integration: symplectic (semi-implicit) Euler with a fixed time step and global viscous damping,
!   v <- v + dt (F/m - c v),   x <- x + dt v.
module dem_integrate
    use dem_parameters
    implicit none
contains

    subroutine advance(n, mass, fx, fy, fz, vx, vy, vz, x, y, z)
        integer, intent(in) :: n
        real(dp), intent(in) :: mass(max_particles), fx(max_particles), fy(max_particles), fz(max_particles)
        real(dp), intent(inout) :: vx(max_particles), vy(max_particles), vz(max_particles)
        real(dp), intent(inout) :: x(max_particles), y(max_particles), z(max_particles)
        integer :: i
        do i = 1, n
            vx(i) = vx(i) + time_step * (fx(i) / mass(i) - damping_rate * vx(i))
            vy(i) = vy(i) + time_step * (fy(i) / mass(i) - damping_rate * vy(i))
            vz(i) = vz(i) + time_step * (fz(i) / mass(i) - damping_rate * vz(i))
            x(i) = x(i) + time_step * vx(i)
            y(i) = y(i) + time_step * vy(i)
            z(i) = z(i) + time_step * vz(i)
        end do
    end subroutine advance

    ! Largest squared displacement of any sphere since the reference positions (the last list rebuild).
    real(dp) function max_displacement_squared(n, x, y, z, x0, y0, z0)
        integer, intent(in) :: n
        real(dp), intent(in) :: x(max_particles), y(max_particles), z(max_particles)
        real(dp), intent(in) :: x0(max_particles), y0(max_particles), z0(max_particles)
        integer :: i
        real(dp) :: d2
        max_displacement_squared = 0
        do i = 1, n
            d2 = (x(i) - x0(i)) * (x(i) - x0(i)) + (y(i) - y0(i)) * (y(i) - y0(i)) + (z(i) - z0(i)) * (z(i) - z0(i))
            if (d2 > max_displacement_squared) max_displacement_squared = d2
        end do
    end function max_displacement_squared

    real(dp) function kinetic_energy(n, mass, vx, vy, vz)
        integer, intent(in) :: n
        real(dp), intent(in) :: mass(max_particles), vx(max_particles), vy(max_particles), vz(max_particles)
        integer :: i
        kinetic_energy = 0
        do i = 1, n
            kinetic_energy = kinetic_energy + 0.5_dp * mass(i) * (vx(i) * vx(i) + vy(i) * vy(i) + vz(i) * vz(i))
        end do
    end function kinetic_energy

end module dem_integrate
