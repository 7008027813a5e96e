# Bundles the replay page into one HTML file, with no node and no network:
#   cmake -DIN=<viewer dir> -DOUT=<file.html> [-DMODULES="a.js;b.js"] -P bundle.cmake
#
# The ES modules are concatenated, in dependency order, into one <script type="module">: each
# module's `import ... from` lines are dropped and its `export ` keywords removed, so the modules
# share one scope (their top-level names must be unique across files, and imports are written
# one per line). style.css is inlined in a <style> element. The output keeps the line
# <!--MEDEA-DATA--> where `medea view` puts the run's data scripts.

if(NOT DEFINED IN OR NOT DEFINED OUT)
  message(FATAL_ERROR "usage: cmake -DIN=<viewer dir> -DOUT=<file.html> -P bundle.cmake")
endif()
if(NOT DEFINED MODULES)
  # Every module after the modules it imports (checked below).
  set(MODULES
    sun.js colours.js food.js timeline.js decode.js density.js genealogy.js links.js rays.js
    robot_sprites.js arena.js charts.js tree_view.js robot_panel.js main.js)
endif()

# Fails if `text` holds something that would end or confuse its HTML element early.
function(check_inlinable name text)
  string(TOLOWER "${text}" lower)
  foreach(bad "</script" "<!--" "</style")
    string(FIND "${lower}" "${bad}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "bundle.cmake: ${name} contains \"${bad}\", which cannot be inlined")
    endif()
  endforeach()
endfunction()

set(script "")
set(bundled "")
foreach(module IN LISTS MODULES)
  file(READ "${IN}/${module}" text)
  set(text "\n${text}")
  # Each import must name a module already in the bundle.
  string(REGEX MATCHALL "\nimport [^\n]*" imports "${text}")
  foreach(line IN LISTS imports)
    if(line MATCHES "from \"\\./([A-Za-z0-9_]+\\.js)\"")
      list(FIND bundled "${CMAKE_MATCH_1}" found)
      if(found EQUAL -1)
        message(FATAL_ERROR "bundle.cmake: ${module} imports ${CMAKE_MATCH_1}, which is not bundled before it")
      endif()
    elseif(line MATCHES "from ")
      message(FATAL_ERROR "bundle.cmake: ${module}: only imports of ./NAME.js are bundled: ${line}")
    endif()
  endforeach()
  string(REGEX REPLACE "\nimport [^\n]*" "\n" text "${text}")
  string(REGEX REPLACE "\nexport " "\n" text "${text}")
  if(text MATCHES "\n(import|export)[ {]")
    message(FATAL_ERROR "bundle.cmake: ${module} has an import or export the bundler cannot strip")
  endif()
  check_inlinable("${module}" "${text}")
  string(APPEND script "\n// ---- ${module} ----${text}")
  list(APPEND bundled "${module}")
endforeach()

file(READ "${IN}/style.css" style)
check_inlinable("style.css" "${style}")
file(READ "${IN}/page.html" page)
foreach(marker "<!--MEDEA-STYLE-->" "<!--MEDEA-SCRIPT-->" "<!--MEDEA-DATA-->")
  string(FIND "${page}" "${marker}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "bundle.cmake: page.html has no ${marker}")
  endif()
endforeach()
string(REPLACE "<!--MEDEA-STYLE-->" "<style>\n${style}</style>" page "${page}")
string(REPLACE "<!--MEDEA-SCRIPT-->" "<script type=\"module\">${script}</script>" page "${page}")
file(WRITE "${OUT}" "${page}")
