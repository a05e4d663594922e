# The layering rule that matters most, enforced at configure time: the
# estimation side (common, whisker_model, robot_model, io, slam, replay) never
# links Bullet, so an estimator can never see the simulator. A folder states
# the rule for its library with wb_forbid_bullet(target); after every folder
# is added, wb_check_layering() walks each such target's link closure and
# stops the configure naming the path by which Bullet got in.
#
# -DWB_LAYERING_PROBE=<target> links wb_physics into <target> on purpose; the
# ctest layering.bullet_is_refused_in_* configures with it and expects the
# refusal.

set(WB_BULLET_PATTERN "^(PkgConfig::BULLET|wb_physics|wb_simulator)$|Bullet(Dynamics|Collision|LinearMath)")

function(wb_forbid_bullet target)
  set_property(GLOBAL APPEND PROPERTY WB_BULLET_FREE_TARGETS ${target})
endfunction()

# Appends to `out` the path (a;b;c) from `item` to a Bullet library, or nothing.
function(_wb_find_bullet item path out)
  string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" item "${item}")
  if(item MATCHES "${WB_BULLET_PATTERN}")
    set(${out} "${path};${item}" PARENT_SCOPE)
    return()
  endif()
  if(NOT TARGET ${item} OR "${item}" IN_LIST path)
    return()
  endif()
  get_target_property(links ${item} LINK_LIBRARIES)
  get_target_property(interface ${item} INTERFACE_LINK_LIBRARIES)
  foreach(link IN LISTS links interface)
    if(link AND NOT link MATCHES "-NOTFOUND$")
      _wb_find_bullet("${link}" "${path};${item}" found)
      if(found)
        set(${out} "${found}" PARENT_SCOPE)
        return()
      endif()
    endif()
  endforeach()
endfunction()

function(wb_check_layering)
  if(WB_LAYERING_PROBE)
    target_link_libraries(${WB_LAYERING_PROBE} PUBLIC wb_physics)
  endif()
  get_property(targets GLOBAL PROPERTY WB_BULLET_FREE_TARGETS)
  foreach(target IN LISTS targets)
    _wb_find_bullet(${target} "" found)
    if(found)
      list(REMOVE_AT found 0)
      list(JOIN found " -> " chain)
      message(FATAL_ERROR "layering: ${target} must not link Bullet (docs/architecture.md), but links it through "
                          "${chain}")
    endif()
  endforeach()
endfunction()
