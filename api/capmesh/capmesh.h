/* capmesh/capmesh.h: includes every public capmesh C header. */
#ifndef CAPMESH_CAPMESH_H
#define CAPMESH_CAPMESH_H

#include "capmesh/common.h"
#include "capmesh/host.h"
#include "capmesh/plugin.h"
#include "capmesh/kernel.h"
#include "capmesh/mesher.h"
#include "capmesh/ext/singularities.h"
#include "capmesh/ext/model_factory.h"
#include "capmesh/ext/local_projection.h"

#endif /* CAPMESH_CAPMESH_H */
