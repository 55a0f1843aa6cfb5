// The one OpenGL include of Nusselt: glad's generated GL 4.5 core loader with KHR_debug, built
// in debug-wrapper mode so that every GL call can be checked (see debug_output.h). Regenerate:
//   glad --quiet --reproducible --api gl:core=4.5 --extensions GL_KHR_debug
//        --out-path engine/gl/glad c --debug          (pip package glad2==2.0.8)
#pragma once
#include <glad/gl.h>
