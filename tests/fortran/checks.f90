! Minimal assertions for the Fortran tests: each check prints a line on failure and counts it;
! finish_checks() stops with a non-zero exit code if anything failed (ctest reads the exit code).
module checks
    use, intrinsic :: iso_fortran_env, only: real64, error_unit, output_unit
    implicit none
    private
    public :: check, check_close, check_equal, check_contains, finish_checks
    integer, save :: failures = 0, passes = 0

    interface check_equal
        module procedure check_equal_integer, check_equal_string, check_equal_real
    end interface check_equal

contains

    subroutine record(ok, what, detail)
        logical, intent(in) :: ok
        character(len=*), intent(in) :: what, detail
        if (ok) then
            passes = passes + 1
        else
            failures = failures + 1
            write (error_unit, '(a)') "FAIL: " // what // ": " // detail
        end if
    end subroutine record

    subroutine check(condition, what)
        logical, intent(in) :: condition
        character(len=*), intent(in) :: what
        call record(condition, what, "condition is false")
    end subroutine check

    ! |got - expected| <= rtol |expected| (+ atol, default 0).
    subroutine check_close(got, expected, rtol, what, atol)
        real(real64), intent(in) :: got, expected, rtol
        character(len=*), intent(in) :: what
        real(real64), intent(in), optional :: atol
        character(len=200) :: detail
        real(real64) :: tolerance
        tolerance = rtol * abs(expected)
        if (present(atol)) tolerance = tolerance + atol
        write (detail, '(a, es25.17, a, es25.17, a, es10.3)') "got ", got, ", expected ", expected, &
            ", relative difference ", abs(got - expected) / max(abs(expected), tiny(1.0_real64))
        call record(abs(got - expected) <= tolerance, what, trim(detail))
    end subroutine check_close

    subroutine check_equal_real(got, expected, what)
        real(real64), intent(in) :: got, expected
        character(len=*), intent(in) :: what
        character(len=120) :: detail
        write (detail, '(a, es25.17, a, es25.17)') "got ", got, ", expected exactly ", expected
        call record(got == expected, what, trim(detail))
    end subroutine check_equal_real

    subroutine check_equal_integer(got, expected, what)
        integer, intent(in) :: got, expected
        character(len=*), intent(in) :: what
        character(len=80) :: detail
        write (detail, '(a, i0, a, i0)') "got ", got, ", expected ", expected
        call record(got == expected, what, trim(detail))
    end subroutine check_equal_integer

    subroutine check_equal_string(got, expected, what)
        character(len=*), intent(in) :: got, expected
        character(len=*), intent(in) :: what
        call record(got == expected, what, 'got "' // got // '", expected "' // expected // '"')
    end subroutine check_equal_string

    subroutine check_contains(text, part, what)
        character(len=*), intent(in) :: text, part
        character(len=*), intent(in) :: what
        call record(index(text, part) > 0, what, '"' // trim(text) // '" does not contain "' // part // '"')
    end subroutine check_contains

    subroutine finish_checks(name)
        character(len=*), intent(in) :: name
        write (output_unit, '(a, ": ", i0, " checks passed, ", i0, " failed")') name, passes, failures
        if (failures > 0) error stop 1
    end subroutine finish_checks

end module checks
