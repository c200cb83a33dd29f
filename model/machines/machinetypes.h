#pragma once

// Declarations of each machine type's descriptor. Only machinetypes.cpp lists them all.

#include "machines/machine.h"

namespace lpg {

const MachineType& materialHandlerType();
const MachineType& forestForwarderType();
const MachineType& tractorType();
const MachineType& forkliftType();
const MachineType& excavatorType();
const MachineType& wheelLoaderType();

} // namespace lpg
