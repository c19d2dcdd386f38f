"""Load, step, free and dlclose the FMU's shared library in a worker thread that then exits,
CYCLES times (the crash pattern of Rust cdylibs unloaded with dlclose: thread-local destructors
left pointing into unmapped code). Run as a subprocess by test_package_fmu.py, so a crash shows
as a signal exit status.

    python dlclose_cycles.py FMU CYCLES

Prints `mapped-after-dlclose <bool>` (the library stays mapped: -z nodelete) and
`cycles <n> ok`."""

import sys
import threading

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy import freeLibrary


def mapped(path: str) -> bool:
    with open("/proc/self/maps") as f:
        return any(path in line for line in f)


def cycle(unzipdir, md, errors, k):
    try:
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                        modelIdentifier=md.coSimulation.modelIdentifier, instanceName=f"cycle{k}")
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        vr = [v.valueReference for v in md.modelVariables if v.name == "cable[1].tension"]
        t = 0.0
        for _ in range(10):
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=360.0)
            t += 360.0
        value = fmu.getReal(vr)[0]
        if not 1.0 <= value <= 1000.0:
            errors.append(f"cycle {k}: tension {value}")
        fmu.terminate()
        fmu.freeInstance()  # fmi2FreeInstance
        freeLibrary(fmu.dll._handle)  # dlclose
    except Exception as e:  # noqa: BLE001
        errors.append(f"cycle {k}: {e!r}")


def main() -> int:
    fmu_path, cycles = sys.argv[1], int(sys.argv[2])
    unzipdir = extract(fmu_path)
    md = read_model_description(unzipdir)
    so = f"{unzipdir}/binaries/linux64/{md.coSimulation.modelIdentifier}.so"
    errors: list = []
    for k in range(cycles):
        th = threading.Thread(target=cycle, args=(unzipdir, md, errors, k))
        th.start()
        th.join()
        if errors:
            break
    print(f"mapped-after-dlclose {mapped(so)}")
    if errors:
        print("\n".join(errors))
        return 1
    print(f"cycles {cycles} ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
