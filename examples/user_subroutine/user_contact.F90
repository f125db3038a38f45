! user_contact.F90 — the Fortran twin of user_contact.c: a vucontact user subroutine (vucontact.h) that evaluates each
! block with epcontact's batched Thornton law, reaching the library only through dlopen(EPCONTACT_LIBRARY) and
! epc_get_api. The function-table entries are C function pointers; c_f_procpointer turns them into Fortran
! procedure pointers with the interfaces of epcontact_dl.
!
! Thread safety: the solver may call this from several threads at once. The one-time setup runs under a pthread
! mutex; the module variables it sets are read only afterwards. Compile with -frecursive (or -fopenmp) so that
! gfortran keeps local variables on the stack, not in static storage shared by the threads.

! The ABI this subroutine was written against; the tests build a copy with EPC_ABI_VERSION + 1.
#ifndef USER_CONTACT_ABI
#define USER_CONTACT_ABI EPC_ABI_VERSION_NUMBER
#endif

module user_contact_setup
    use, intrinsic :: iso_c_binding
    use, intrinsic :: iso_fortran_env, only: error_unit, output_unit
    use epcontact_dl
    use posix_dl
    implicit none
    private
    public :: ensure_set_up, complain, law, law_state_size, setup_props, batch_init, batch_update, last_error

    character(len=*), parameter :: library_variable = 'EPCONTACT_LIBRARY'

    integer(c_int64_t), save :: setup_mutex(mutex_storage) = 0
    logical, save :: setup_done = .false., setup_ok = .false. ! guarded by setup_mutex
    ! Written once under setup_mutex; only read afterwards.
    type(c_ptr), save :: law = c_null_ptr
    integer(c_int64_t), save :: law_state_size = 0
    real(c_double), save :: setup_props(3) = 0
    procedure(epc_batch_init_function), pointer, save :: batch_init => null()
    procedure(epc_batch_update_function), pointer, save :: batch_update => null()
    procedure(epc_string_function), pointer, save :: last_error => null()

contains

    subroutine complain(message)
        character(len=*), intent(in) :: message
        write (error_unit, '(a)') 'user_contact (Fortran): error: '//message
        flush (error_unit)
    end subroutine complain

    function text(number) result(string)
        integer(c_int64_t), intent(in) :: number
        character(len=:), allocatable :: string
        character(len=24) :: buffer
        write (buffer, '(i0)') number
        string = trim(buffer)
    end function text

    ! True once the library is loaded and the law created; the first caller does it, every later caller waits for it.
    logical function ensure_set_up(nprops, props) result(ok)
        integer(c_int32_t), intent(in) :: nprops
        real(c_double), intent(in) :: props(*)
        integer(c_int) :: lock_status
        lock_status = pthread_mutex_lock(setup_mutex)
        if (.not. setup_done) then
            setup_ok = set_up(nprops, props)
            setup_done = .true.
        end if
        ok = setup_ok
        lock_status = pthread_mutex_unlock(setup_mutex)
    end function ensure_set_up

    logical function set_up(nprops, props) result(ok)
        integer(c_int32_t), intent(in) :: nprops
        real(c_double), intent(in) :: props(*)
        character(len=:), allocatable :: path
        integer :: length, status
        type(c_ptr) :: library, table_address, created
        type(c_funptr) :: symbol
        procedure(epc_get_api_function), pointer :: get_api
        procedure(epc_law_config_init_function), pointer :: law_config_init
        procedure(epc_law_create_function), pointer :: law_create
        procedure(epc_law_state_size_function), pointer :: state_size
        procedure(epc_string_function), pointer :: version_string
        type(epc_api), pointer :: table
        type(epc_law_config) :: config
        integer(c_int32_t) :: api_status
        integer(c_int64_t) :: size

        ok = .false.
        call get_environment_variable(library_variable, length=length, status=status)
        if (status /= 0 .or. length == 0) then
            call complain(library_variable//' is not set: set it to the path of libepcontact.so.'// &
                          text(int(USER_CONTACT_ABI, c_int64_t)))
            return
        end if
        allocate (character(len=length) :: path)
        call get_environment_variable(library_variable, value=path)

        ! RTLD_LOCAL: epcontact's symbols stay out of the solver's global namespace.
        library = dlopen(c_path(path), ior(RTLD_NOW, RTLD_LOCAL))
        if (.not. c_associated(library)) then
            call complain('cannot load '//library_variable//'='//path//': '//c_string(dlerror()))
            return
        end if
        symbol = dlsym(library, c_path('epc_get_api'))
        if (.not. c_associated(symbol)) then
            call complain(library_variable//'='//path//' has no symbol epc_get_api: it is not an epcontact library')
            return
        end if
        call c_f_procpointer(symbol, get_api)
        table_address = c_null_ptr
        api_status = get_api(USER_CONTACT_ABI, table_address)
        if (api_status /= EPC_OK .or. .not. c_associated(table_address)) then
            call complain(library_variable//'='//path//' cannot serve ABI '//text(int(USER_CONTACT_ABI, c_int64_t))// &
                          ' (epc_get_api returned '//text(int(api_status, c_int64_t))//status_name(api_status)// &
                          '): this subroutine needs libepcontact.so.'//text(int(USER_CONTACT_ABI, c_int64_t)))
            return
        end if
        call c_f_pointer(table_address, table)
        ! A table only grows; this prefix (all of 0.1.0) must be there.
        if (table%struct_size < c_sizeof(table)) then
            call complain(library_variable//'='//path//' has a function table of '//text(table%struct_size)// &
                          ' bytes, this subroutine needs '//text(int(c_sizeof(table), c_int64_t)))
            return
        end if
        if (nprops < 3) then
            call complain('needs 3 interaction properties (E, nu, sigma_y), the solver passes nprops = '// &
                          text(int(nprops, c_int64_t)))
            return
        end if

        call c_f_procpointer(table%law_config_init, law_config_init)
        call c_f_procpointer(table%law_create, law_create)
        call c_f_procpointer(table%law_state_size, state_size)
        call c_f_procpointer(table%version_string, version_string)
        call c_f_procpointer(table%last_error, last_error)
        call c_f_procpointer(table%batch_init, batch_init)
        call c_f_procpointer(table%batch_update, batch_update)

        api_status = law_config_init(config)
        config%law = EPC_LAW_THORNTON
        config%second_body = EPC_BODY_RIGID_FLAT
        config%material1 = epc_material(props(1), props(2), props(3))
        created = c_null_ptr
        if (law_create(config, created) /= EPC_OK) then
            call complain('cannot create the Thornton law from props: '//c_string(last_error()))
            return
        end if
        size = 0
        api_status = state_size(created, size)
        law = created
        law_state_size = size
        setup_props = props(1:3)
        write (output_unit, '(a)') 'user_contact (Fortran): epcontact '//c_string(version_string())//' (ABI '// &
            text(int(table%abi_version, c_int64_t))//') from '//path//'; Thornton law, '//text(size)// &
            ' state variables per contact'
        flush (output_unit)
        ! The law lives until the process ends, like the analysis; the library is never unloaded.
        ok = .true.
    end function set_up

    function status_name(status) result(name)
        integer(c_int32_t), intent(in) :: status
        character(len=:), allocatable :: name
        select case (status)
        case (EPC_ERR_ABI_VERSION)
            name = ', EPC_ERR_ABI_VERSION'
        case (EPC_ERR_NULL_POINTER)
            name = ', EPC_ERR_NULL_POINTER'
        case default
            name = ''
        end select
    end function status_name
end module user_contact_setup

subroutine vucontact(nblock, nstate, nprops, props, kinc, overlap, radius, state_old, state_new, force, stiffness, &
                     error_flag) bind(C, name="vucontact")
    use, intrinsic :: iso_c_binding
    use epcontact_dl, only: epc_batch, EPC_OK
    use posix_dl, only: c_string
    use user_contact_setup
    implicit none
    integer(c_int32_t), intent(in) :: nblock, nstate, nprops, kinc
    real(c_double), intent(in) :: props(nprops)
    real(c_double), intent(in), target :: overlap(nblock), radius(nblock)
    real(c_double), intent(in) :: state_old(nblock, nstate)
    real(c_double), intent(inout), target :: state_new(nblock, nstate), force(nblock), stiffness(nblock)
    integer(c_int32_t), intent(out) :: error_flag
    type(epc_batch) :: batch
    integer(c_int32_t) :: status
    character(len=24) :: number, needed

    error_flag = 1
    if (.not. ensure_set_up(nprops, props)) return ! the reason was printed by the call that tried
    if (nstate < law_state_size) then
        write (number, '(i0)') nstate
        write (needed, '(i0)') law_state_size
        call complain('the Thornton law needs '//trim(needed)//' state variables per contact, the solver '// &
                      'provides nstate = '//trim(number))
        return
    end if
    if (any(props(1:3) /= setup_props)) then
        call complain('props changed after the first call: this subroutine serves one interaction property set')
        return
    end if

    ! State variables beyond the law's are the user's own: carry them over unchanged.
    state_new = state_old
    status = batch_init(batch)
    batch%count = nblock
    batch%overlap = c_loc(overlap)
    batch%effective_radius = c_loc(radius)
    ! state_new(nblock, nstate) is structure-of-arrays: slot k of contact i is element i + k*nblock.
    batch%state = c_loc(state_new)
    batch%state_slot_stride = nblock
    batch%state_contact_stride = 1
    batch%force = c_loc(force)
    batch%stiffness = c_loc(stiffness)
    if (batch_update(law, batch) /= EPC_OK) then
        write (number, '(i0)') kinc
        call complain('increment '//trim(number)//': '//c_string(last_error()))
        return
    end if
    error_flag = 0
end subroutine vucontact
