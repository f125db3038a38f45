! posix_dl — the few POSIX calls a Fortran user subroutine needs to load a C library at run time (dlopen, dlsym,
! dlerror), to turn C strings into Fortran ones, and to guard a one-time setup with a mutex. Linux (glibc/musl).
module posix_dl
    use, intrinsic :: iso_c_binding, only: c_int, c_int64_t, c_size_t, c_char, c_ptr, c_funptr, c_associated, &
        c_f_pointer, c_null_char
    implicit none
    private
    public :: dlopen, dlsym, dlerror, c_string, c_path, pthread_mutex_lock, pthread_mutex_unlock
    public :: RTLD_NOW, RTLD_LOCAL, mutex_storage

    integer(c_int), parameter :: RTLD_NOW = 2, RTLD_LOCAL = 0 ! <dlfcn.h> on Linux

    ! Storage for a pthread_mutex_t: 40 bytes on x86_64 glibc, 48 on aarch64; PTHREAD_MUTEX_INITIALIZER is all
    ! zero bits there, so a zero-filled `save` array is a statically initialised mutex. 16 words leave room.
    integer, parameter :: mutex_storage = 16

    interface
        function dlopen(filename, flags) bind(C, name="dlopen") result(handle)
            import :: c_char, c_int, c_ptr
            character(kind=c_char), dimension(*), intent(in) :: filename
            integer(c_int), value :: flags
            type(c_ptr) :: handle
        end function dlopen
        ! dlsym returns void*; POSIX requires it to hold function addresses, so take it as a C function pointer.
        function dlsym(handle, symbol) bind(C, name="dlsym") result(address)
            import :: c_char, c_ptr, c_funptr
            type(c_ptr), value :: handle
            character(kind=c_char), dimension(*), intent(in) :: symbol
            type(c_funptr) :: address
        end function dlsym
        function dlerror() bind(C, name="dlerror") result(message)
            import :: c_ptr
            type(c_ptr) :: message
        end function dlerror
        function pthread_mutex_lock(mutex) bind(C, name="pthread_mutex_lock") result(status)
            import :: c_int, c_int64_t
            integer(c_int64_t), dimension(*), intent(inout) :: mutex
            integer(c_int) :: status
        end function pthread_mutex_lock
        function pthread_mutex_unlock(mutex) bind(C, name="pthread_mutex_unlock") result(status)
            import :: c_int, c_int64_t
            integer(c_int64_t), dimension(*), intent(inout) :: mutex
            integer(c_int) :: status
        end function pthread_mutex_unlock
        function strlen(string) bind(C, name="strlen") result(length)
            import :: c_ptr, c_size_t
            type(c_ptr), value :: string
            integer(c_size_t) :: length
        end function strlen
    end interface

contains

    ! A Fortran copy of a NUL-terminated C string ('' for NULL).
    function c_string(pointer) result(string)
        type(c_ptr), intent(in) :: pointer
        character(len=:), allocatable :: string
        character(kind=c_char), pointer :: chars(:)
        integer :: n, i
        if (.not. c_associated(pointer)) then
            string = ''
            return
        end if
        n = int(strlen(pointer))
        call c_f_pointer(pointer, chars, [n])
        allocate (character(len=n) :: string)
        do i = 1, n
            string(i:i) = chars(i)
        end do
    end function c_string

    ! A path or name with the trailing NUL that C expects.
    function c_path(string) result(terminated)
        character(len=*), intent(in) :: string
        character(kind=c_char, len=len(string) + 1) :: terminated
        terminated = string//c_null_char
    end function c_path
end module posix_dl
