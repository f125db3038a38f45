! Independent expected values for the tests, written from the formulas (docs/physics.md), not from the
! library: Hertz, the project-default yield pressure, Thornton's loading line and unloading curve.
module closed_forms
    use, intrinsic :: iso_fortran_env, only: real64
    implicit none
    private
    integer, parameter :: dp = real64
    real(dp), parameter, public :: pi = 3.141592653589793238462643383279502884_dp
    public :: plane_strain_modulus, yield_pressure, yield_overlap, hertz_force, hertz_stiffness
    public :: thornton_loading_force, thornton_unloading_force, thornton_residual_overlap
contains
    ! E/(1 - nu^2): a body's share, so 1/E* = 1/E'1 + 1/E'2 (a rigid flat adds nothing).
    pure real(dp) function plane_strain_modulus(e, nu)
        real(dp), intent(in) :: e, nu
        plane_strain_modulus = e / (1 - nu**2)
    end function plane_strain_modulus

    ! p_y = 1.295 exp(0.736 nu) sigma_y (Jackson & Green 2005, the project default).
    pure real(dp) function yield_pressure(nu, sigma_y)
        real(dp), intent(in) :: nu, sigma_y
        yield_pressure = 1.295_dp * exp(0.736_dp * nu) * sigma_y
    end function yield_pressure

    ! delta_y = R* (pi p_y / (2 E*))^2 (Rathbone et al. 2015, Eq. 2).
    pure real(dp) function yield_overlap(rstar, estar, py)
        real(dp), intent(in) :: rstar, estar, py
        yield_overlap = rstar * (pi * py / (2 * estar))**2
    end function yield_overlap

    ! F = 4/3 E* sqrt(R) delta^(3/2).
    pure real(dp) function hertz_force(estar, radius, overlap)
        real(dp), intent(in) :: estar, radius, overlap
        hertz_force = 4.0_dp / 3.0_dp * estar * sqrt(radius) * overlap**1.5_dp
    end function hertz_force

    ! dF/d(delta) = 2 E* a, a = sqrt(R delta).
    pure real(dp) function hertz_stiffness(estar, radius, overlap)
        real(dp), intent(in) :: estar, radius, overlap
        hertz_stiffness = 2 * estar * sqrt(radius * overlap)
    end function hertz_stiffness

    ! Thornton virgin loading: Hertz up to delta_y, then F = F_y + pi p_y R* (delta - delta_y).
    pure real(dp) function thornton_loading_force(estar, rstar, py, overlap)
        real(dp), intent(in) :: estar, rstar, py, overlap
        real(dp) :: dy
        dy = yield_overlap(rstar, estar, py)
        if (overlap <= dy) then
            thornton_loading_force = hertz_force(estar, rstar, overlap)
        else
            thornton_loading_force = hertz_force(estar, rstar, dy) + pi * py * rstar * (overlap - dy)
        end if
    end function thornton_loading_force

    ! Residual overlap after unloading from (delta_max, F_max): R_un = R* F_Hertz(delta_max) / F_max,
    ! delta_min = delta_max - (F_max / (4/3 E* sqrt(R_un)))^(2/3).
    pure real(dp) function thornton_residual_overlap(estar, rstar, py, dmax)
        real(dp), intent(in) :: estar, rstar, py, dmax
        real(dp) :: fmax, run
        fmax = thornton_loading_force(estar, rstar, py, dmax)
        run = rstar * hertz_force(estar, rstar, dmax) / fmax
        thornton_residual_overlap = dmax - (fmax / (4.0_dp / 3.0_dp * estar * sqrt(run)))**(2.0_dp / 3.0_dp)
    end function thornton_residual_overlap

    ! Unloading below the maximum: F = 4/3 E* sqrt(R_un) (delta - delta_min)^(3/2), 0 below delta_min.
    pure real(dp) function thornton_unloading_force(estar, rstar, py, dmax, overlap)
        real(dp), intent(in) :: estar, rstar, py, dmax, overlap
        real(dp) :: fmax, run, dmin
        fmax = thornton_loading_force(estar, rstar, py, dmax)
        run = rstar * hertz_force(estar, rstar, dmax) / fmax
        dmin = thornton_residual_overlap(estar, rstar, py, dmax)
        thornton_unloading_force = 0
        if (overlap > dmin) thornton_unloading_force = hertz_force(estar, run, overlap - dmin)
    end function thornton_unloading_force
end module closed_forms
