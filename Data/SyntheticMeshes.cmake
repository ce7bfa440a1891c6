# Synthetic ground-truth pairs (Data/Synthetic.md): at build time, mimesh_make_synthetic
# turns each input below into S^2 = a remeshed, smoothly deformed copy, written beside the
# inputs into ${MIMESH_MESH_DIR} as NAME.off with a JSON sidecar NAME.json. The target
# mimesh_synthetic_meshes is part of ALL, so a plain build always makes them. Each case also
# gets a base interpolation mesh for (input, NAME.off), NAME.base.json one level up (beside the
# other base meshes, whose inputs are meshes/NAME.off): 44 base vertices proposed on the input,
# matched on NAME.off through the true preimages.
# Each case: output name, input mesh, deformation, amount.
set(MIMESH_SYNTHETIC_CASES
  "hand_bent hand bend 40"
  "homer_twisted homer twist 45"
  "cactus_scaled cactus scale 30")
set(MIMESH_SYNTHETIC_BASE_VERTICES 44)
get_filename_component(_data_dir "${MIMESH_MESH_DIR}" DIRECTORY)
set(_synthetic_outputs "")
foreach(_case IN LISTS MIMESH_SYNTHETIC_CASES)
  separate_arguments(_case)
  list(GET _case 0 _name)
  list(GET _case 1 _input)
  list(GET _case 2 _deformation)
  list(GET _case 3 _amount)
  set(_off "${MIMESH_MESH_DIR}/${_name}.off")
  set(_json "${MIMESH_MESH_DIR}/${_name}.json")
  set(_base "${_data_dir}/${_name}.base.json")
  add_custom_command(
    OUTPUT "${_off}" "${_json}" "${_base}"
    COMMAND mimesh_make_synthetic "${MIMESH_MESH_DIR}/${_input}.off" "${_off}"
      --deformation ${_deformation} --amount ${_amount} --sidecar "${_json}"
      --base "${_base}" --base-vertices ${MIMESH_SYNTHETIC_BASE_VERTICES}
    DEPENDS mimesh_make_synthetic "${MIMESH_MESH_DIR}/${_input}.off"
    COMMENT "Making the synthetic pair ${_name}.off (${_input}.off, ${_deformation} ${_amount}) and its base mesh"
    VERBATIM)
  list(APPEND _synthetic_outputs "${_off}" "${_json}" "${_base}")
endforeach()
add_custom_target(mimesh_synthetic_meshes ALL DEPENDS ${_synthetic_outputs})
