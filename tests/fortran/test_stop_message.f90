! A failing call WITHOUT `stat` must stop the program with a message that names the procedure, the status and
! the library's detail. Run with one case name; ctest checks the output (PASS_REGULAR_EXPRESSION) and that the
! program did not reach its end.
program test_stop_message
    use, intrinsic :: ieee_arithmetic, only: ieee_value, ieee_quiet_nan
    use epcontact
    implicit none
    type(law_handle) :: law
    type(contact_handle) :: contact
    character(len=40) :: case_name
    real(epc_real) :: nan

    nan = ieee_value(1.0_epc_real, ieee_quiet_nan)
    call get_command_argument(1, case_name)
    select case (trim(case_name))
    case ("nan-modulus")
        call law%create("thornton", epc_material(nan, 0.3_epc_real, 1.0e8_epc_real))
    case ("wrong-state-size")
        call law%create("thornton", epc_material(1.0e9_epc_real, 0.3_epc_real, 1.0e7_epc_real))
        call contact%create(law, 1.0e-3_epc_real)
        call contact%set_state([0.0_epc_real], 1)
    case ("negative-radius")
        call law%create("hertz", epc_material(1.0e9_epc_real, 0.3_epc_real, 0.0_epc_real))
        call contact%create(law, -1.0e-3_epc_real)
    case default
        error stop "usage: test_stop_message nan-modulus|wrong-state-size|negative-radius"
    end select
    ! Reaching this line is the failure ctest looks for (FAIL_REGULAR_EXPRESSION).
    print '(a)', "NOT STOPPED"
end program test_stop_message
