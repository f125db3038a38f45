! The Fortran side of fortran_mirror_layout.c: size and component offsets (bytes, in declaration order) of the
! bind(C) mirrors in examples/user_subroutine/epcontact_dl.f90, as gfortran lays them out.
module mirror_layout_probe
    use, intrinsic :: iso_c_binding
    use epcontact_dl
    implicit none
    private
    public :: mirror_layout

contains

    integer(c_int64_t) function offset(base, component)
        type(c_ptr), intent(in) :: base, component
        offset = transfer(component, 0_c_intptr_t) - transfer(base, 0_c_intptr_t)
    end function offset

    ! which: 1 epc_material, 2 epc_law_config, 3 epc_batch, 4 epc_api. layout(1) = size, layout(2:) = offsets.
    ! Returns how many entries were written (0 for an unknown `which` or too small a capacity).
    integer(c_int) function mirror_layout(which, layout, capacity) bind(C, name="fortran_mirror_layout")
        integer(c_int), value :: which, capacity
        integer(c_int64_t), intent(out) :: layout(capacity)
        type(epc_material), target :: m
        type(epc_law_config), target :: c
        type(epc_batch), target :: b
        type(epc_api), target :: a
        integer(c_int64_t) :: l(64)
        integer :: n
        select case (which)
        case (1)
            l(1:4) = [int(c_sizeof(m), c_int64_t), offset(c_loc(m), c_loc(m%youngs_modulus)), &
                      offset(c_loc(m), c_loc(m%poisson_ratio)), offset(c_loc(m), c_loc(m%yield_stress))]
            n = 4
        case (2)
            l(1:15) = [int(c_sizeof(c), c_int64_t), offset(c_loc(c), c_loc(c%struct_size)), &
                       offset(c_loc(c), c_loc(c%law)), offset(c_loc(c), c_loc(c%second_body)), &
                       offset(c_loc(c), c_loc(c%material1)), offset(c_loc(c), c_loc(c%material2)), &
                       offset(c_loc(c), c_loc(c%yield_pressure_factor)), offset(c_loc(c), c_loc(c%parameter_count)), &
                       offset(c_loc(c), c_loc(c%effects)), offset(c_loc(c), c_loc(c%parameters)), &
                       offset(c_loc(c), c_loc(c%restitution)), offset(c_loc(c), c_loc(c%friction_coefficient)), &
                       offset(c_loc(c), c_loc(c%rolling_friction)), offset(c_loc(c), c_loc(c%rolling_model)), &
                       offset(c_loc(c), c_loc(c%limit_damping))]
            n = 15
        case (3)
            l(1:32) = [int(c_sizeof(b), c_int64_t), offset(c_loc(b), c_loc(b%struct_size)), &
                       offset(c_loc(b), c_loc(b%count)), offset(c_loc(b), c_loc(b%overlap)), &
                       offset(c_loc(b), c_loc(b%overlap_stride)), offset(c_loc(b), c_loc(b%effective_radius)), &
                       offset(c_loc(b), c_loc(b%effective_radius_stride)), offset(c_loc(b), c_loc(b%effective_mass)), &
                       offset(c_loc(b), c_loc(b%effective_mass_stride)), offset(c_loc(b), c_loc(b%state)), &
                       offset(c_loc(b), c_loc(b%state_slot_stride)), offset(c_loc(b), c_loc(b%state_contact_stride)), &
                       offset(c_loc(b), c_loc(b%force)), offset(c_loc(b), c_loc(b%force_stride)), &
                       offset(c_loc(b), c_loc(b%stiffness)), offset(c_loc(b), c_loc(b%stiffness_stride)), &
                       offset(c_loc(b), c_loc(b%contact_radius)), offset(c_loc(b), c_loc(b%contact_radius_stride)), &
                       offset(c_loc(b), c_loc(b%branch)), offset(c_loc(b), c_loc(b%branch_stride)), &
                       offset(c_loc(b), c_loc(b%overlap_rate)), offset(c_loc(b), c_loc(b%overlap_rate_stride)), &
                       offset(c_loc(b), c_loc(b%normal)), offset(c_loc(b), c_loc(b%normal_stride)), &
                       offset(c_loc(b), c_loc(b%tangential_increment)), &
                       offset(c_loc(b), c_loc(b%tangential_increment_stride)), &
                       offset(c_loc(b), c_loc(b%rotation_increment)), &
                       offset(c_loc(b), c_loc(b%rotation_increment_stride)), &
                       offset(c_loc(b), c_loc(b%tangential_force)), offset(c_loc(b), c_loc(b%tangential_force_stride)), &
                       offset(c_loc(b), c_loc(b%rolling_torque)), offset(c_loc(b), c_loc(b%rolling_torque_stride))]
            n = 32
        case (4)
            ! The table's header fields, then the entries the user subroutine converts with c_f_procpointer.
            l(1:12) = [int(c_sizeof(a), c_int64_t), offset(c_loc(a), c_loc(a%struct_size)), &
                       offset(c_loc(a), c_loc(a%abi_version)), offset(c_loc(a), c_loc(a%version)), &
                       offset(c_loc(a), c_loc(a%version_string)), offset(c_loc(a), c_loc(a%last_error)), &
                       offset(c_loc(a), c_loc(a%law_config_init)), offset(c_loc(a), c_loc(a%law_create)), &
                       offset(c_loc(a), c_loc(a%law_state_size)), offset(c_loc(a), c_loc(a%batch_init)), &
                       offset(c_loc(a), c_loc(a%batch_update)), offset(c_loc(a), c_loc(a%normal_impact))]
            n = 12
        case default
            n = 0
        end select
        if (n > capacity) n = 0
        layout(1:n) = l(1:n)
        mirror_layout = n
    end function mirror_layout
end module mirror_layout_probe
