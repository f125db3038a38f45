! The F77-style EPCF_* routines, called through implicit interfaces exactly as fixed-form code would call them,
! with the constants of epcontact_f77.inc. Expected values are closed forms.
program test_f77_handles
    use closed_forms
    use checks
    implicit none
    include 'epcontact_f77.inc'
    external epcf_law_create, epcf_law_destroy, epcf_state_size, epcf_update, epcf_batch, epcf_error
    double precision, parameter :: e = 70.0d9, nu = 0.33d0, sy = 2.0d8, rstar = 2.0d-3
    integer :: ilaw, ihertz, istat, nstate, k
    double precision :: estar, py, dy, force, stiff, state(2), hist(2, 4), overlap(4), radii(4), forces(4)
    character(len=200) :: message

    estar = plane_strain_modulus(e, nu)
    py = yield_pressure(nu, sy)
    dy = yield_overlap(rstar, estar, py)

    call epcf_law_create('thornton', EPC_BODY_RIGID_FLAT, e, nu, sy, 0d0, 0d0, 0d0, ilaw, istat)
    call check_equal(istat, EPC_OK, "EPCF_LAW_CREATE")
    call check(ilaw >= 1, "a positive handle")
    call epcf_law_create('hertz', EPC_BODY_SPHERE, e, nu, sy, e, nu, sy, ihertz, istat)
    call check_equal(istat, EPC_OK, "EPCF_LAW_CREATE hertz pair")
    call check(ihertz /= ilaw, "distinct handles")
    call epcf_state_size(ilaw, nstate, istat)
    call check_equal(nstate, 2, "EPCF_STATE_SIZE thornton")
    call epcf_state_size(ihertz, nstate, istat)
    call check_equal(nstate, 0, "EPCF_STATE_SIZE hertz")

    ! One contact, the caller keeps the state (as an FEM user subroutine keeps STATEV).
    state = 0
    call epcf_update(ilaw, 4 * dy, rstar, state, force, stiff, istat)
    call check_equal(istat, EPC_OK, "EPCF_UPDATE")
    call check_close(force, thornton_loading_force(estar, rstar, py, 4 * dy), 1d-12, "EPCF_UPDATE plastic force")
    call check_close(stiff, pi * py * rstar, 1d-13, "EPCF_UPDATE plastic stiffness")
    call check_close(state(1), 4 * dy, 1d-15, "EPCF_UPDATE state")
    call epcf_update(ilaw, 3 * dy, rstar, state, force, stiff, istat)
    call check_close(force, thornton_unloading_force(estar, rstar, py, 4 * dy, 3 * dy), 1d-10, "EPCF_UPDATE unloading")
    call epcf_update(ihertz, dy, rstar, state, force, stiff, istat)
    call check_close(force, hertz_force(1 / (2 / estar), rstar, dy), 1d-13, "EPCF_UPDATE hertz sphere pair")

    ! Many contacts, AoS history hist(nstate, n).
    hist = 0
    overlap = [0.5d0, 2d0, 5d0, -1d0] * dy
    radii = rstar
    call epcf_batch(ilaw, 4, overlap, radii, hist, forces, istat)
    call check_equal(istat, EPC_OK, "EPCF_BATCH")
    do k = 1, 4
        call check_close(forces(k), thornton_loading_force(estar, rstar, py, max(overlap(k), 0d0)), 1d-12, &
                         "EPCF_BATCH force", atol=1d-300)
    end do
    call check_close(hist(1, 3), 5 * dy, 1d-15, "EPCF_BATCH AoS state")

    ! Errors: status code, message, state untouched.
    state = [4 * dy, 1d0]
    call epcf_update(ilaw, -dy, -rstar, state, force, stiff, istat)
    call check_equal(istat, EPC_ERR_INVALID_ARGUMENT, "EPCF_UPDATE negative radius")
    call epcf_error(istat, message)
    call check_contains(message, "EPC_ERR_INVALID_ARGUMENT", "EPCF_ERROR status name")
    call check_contains(message, "effective_radius[0] = -0.002", "EPCF_ERROR detail")
    call check(state(1) == 4 * dy .and. state(2) == 1d0, "state untouched")
    call epcf_update(99, dy, rstar, state, force, stiff, istat)
    call check_equal(istat, EPC_ERR_NULL_POINTER, "unknown handle")
    call epcf_error(istat, message)
    call check_contains(message, "ILAW = 99", "unknown handle message")
    call epcf_law_create('thornton', EPC_BODY_RIGID_FLAT, e, 0.5d0, sy, 0d0, 0d0, 0d0, k, istat)
    call check_equal(istat, EPC_ERR_INVALID_ARGUMENT, "nu = 0.5")
    call check_equal(k, 0, "no handle on failure")
    call epcf_error(istat, message)
    call check_contains(message, "poisson_ratio = 0.5", "nu = 0.5 message")
    call epcf_law_create('nosuch', EPC_BODY_RIGID_FLAT, e, nu, sy, 0d0, 0d0, 0d0, k, istat)
    call check_equal(istat, EPC_ERR_UNKNOWN_LAW, "unknown law name")
    call epcf_error(EPC_OK, message)
    call check_contains(message, "EPC_OK", "EPCF_ERROR of EPC_OK")

    call epcf_law_destroy(ilaw, istat)
    call epcf_law_destroy(ilaw, istat) ! harmless twice
    call check_equal(istat, EPC_OK, "destroy twice")
    call epcf_state_size(ilaw, nstate, istat)
    call check_equal(istat, EPC_ERR_NULL_POINTER, "destroyed handle is refused")
    call epcf_law_destroy(ihertz, istat)
    call finish_checks("test_f77_handles")
end program test_f77_handles
