#!/usr/bin/python3
"""Writes a fixed-bed duct case for the coupling half of the stability map.

A straight square duct of nx x ny x nz cubic cells of edge h (slip walls,
laminar air: rho 1.2 kg/m^3, nu 1.5e-5 m^2/s, no gravity) with inlet and
outlet; the gas enters at U.  The bed fills the cells bed0 .. bed1-1 along x
with k^3 spheres of diameter d per cell on a simple cubic lattice centred in
each cell (manualInjection).  particleMotion frozen keeps them fixed: the
only coupling is the drag source, whose stiffness per gas step is the
coupling number N = dt K/(rho alphac) (K = sum beta/V).  particleMotion
moving lets them go (a DEM sub-step of dt/subSteps; their response adds
dt beta/m to N).

Usage:  bedCase.py DIR key=value ...   (keys and defaults: DEFAULTS below)
"""
import math
import os
import sys

DEFAULTS = {
    'nx': 14, 'ny': 4, 'nz': 4,    # cells
    'h': 6e-3,                     # cell edge [m]
    'bed0': 2, 'bed1': 12,         # bed cells along x: [bed0, bed1)
    'k': 3,                        # spheres per cell along each axis
    'd': 2e-3,                     # sphere diameter [m]
    'U': 1.0,                      # inlet velocity [m/s]
    'coupling': 'voidFraction',    # voidFree | voidFraction
    'drag': 'semiImplicit',        # explicit | semiImplicit
    'dt': 1e-3,                    # gas step [s]
    'steps': 60,                   # gas steps
    'motion': 'frozen',            # frozen | moving
    'subSteps': 1000,              # DEM sub-steps per gas step (moving)
    'limit': 2.0,                  # explicitCouplingLimit
    'density': 1123.0,             # particle density [kg/m^3]
    'perturbation': 0.0,           # initial u_x = U (1 + eps cos(2 pi y/W)), eps
    'periodic': 0,                 # 1: cyclic in x, the mean velocity held at U
    'checkInterval': 1000,         # gas steps between the cloud's state checks
}

HEADER = 'FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n'


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'w') as f:
        f.write(text)


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    case = argv[1]
    p = dict(DEFAULTS)
    for arg in argv[2:]:
        key, _, value = arg.partition('=')
        if key not in p:
            sys.exit('bedCase.py: unknown key %s (known: %s)' % (key, ' '.join(p)))
        default = DEFAULTS[key]
        p[key] = (value if isinstance(default, str)
                  else int(float(value)) if isinstance(default, int) else float(value))
    nx, ny, nz, h = int(p['nx']), int(p['ny']), int(p['nz']), p['h']
    L, W = nx * h, ny * h
    H = nz * h
    periodic = int(p['periodic'])
    if periodic:
        ends = ('    left { type cyclic; neighbourPatch right; faces ((0 4 7 3)); }\n'
                '    right { type cyclic; neighbourPatch left; faces ((1 2 6 5)); }\n')
        endValues = 'left { type cyclic; } right { type cyclic; }'
        # The mean gas velocity held at U by a uniform pressure gradient
        write(case + '/constant/fvOptions', HEADER % 'fvOptions'
              + 'meanFlow { type meanVelocityForce; selectionMode all; fields (U); '
              'Ubar (%r 0 0); relaxation 1; }\n' % p['U'])
    else:
        ends = ('    inlet { type patch; faces ((0 4 7 3)); }\n'
                '    outlet { type patch; faces ((1 2 6 5)); }\n')
        endValues = None
    write(case + '/system/blockMeshDict', HEADER % 'blockMeshDict' + f"""
vertices ((0 0 0) ({L} 0 0) ({L} {W} 0) (0 {W} 0) (0 0 {H}) ({L} 0 {H}) ({L} {W} {H}) (0 {W} {H}));
blocks (hex (0 1 2 3 4 5 6 7) ({nx} {ny} {nz}) simpleGrading (1 1 1));
boundary
(
{ends}    walls {{ type wall; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }}
);
""")
    dt, steps = p['dt'], int(p['steps'])
    write(case + '/system/controlDict', HEADER % 'controlDict' + f'''
application pneuBendFoam; startFrom startTime; startTime 0; stopAt endTime;
endTime {dt * steps!r}; deltaT {dt!r}; writeControl timeStep; writeInterval {steps};
purgeWrite 0; writeFormat ascii; writePrecision 12; writeCompression off;
timeFormat general; timePrecision 10; runTimeModifiable false; adjustTimeStep no;
''')
    write(case + '/system/fvSchemes', HEADER % 'fvSchemes' + '''
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linearUpwind grad(U); div(alphaPhi,U) Gauss linearUpwind grad(U);
    div(((alphac*nuEff)*dev2(T(grad(U))))) Gauss linear; div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
''')
    write(case + '/system/fvSolution', HEADER % 'fvSolution' + '''
solvers
{
    p_rgh { solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }
    p_rghFinal { $p_rgh; }
    "U.*" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-10; relTol 0; }
}
PIMPLE { momentumPredictor yes; nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 0;
    p_rghRefCell 0; p_rghRefValue 0; }
''')
    write(case + '/constant/transportProperties', HEADER % 'transportProperties'
          + 'transportModel Newtonian; nu 1.5e-05; rho 1.2;\n')
    write(case + '/constant/turbulenceProperties', HEADER % 'turbulenceProperties'
          + 'simulationType laminar;\n')
    write(case + '/constant/g', 'FoamFile { version 2.0; format ascii; class '
          'uniformDimensionedVectorField; object g; }\ndimensions [0 1 -2 0 0 0 0]; value (0 0 0);\n')
    U, eps = p['U'], p['perturbation']
    # A shear perturbation: divergence-free, untouched by the pressure, so
    # only the drag (and the much weaker viscosity) acts on it
    values = ['(%.12g 0 0)' % (U * (1 + eps * math.cos(2 * math.pi * (j + 0.5) / ny)))
              for l in range(nz) for j in range(ny) for i in range(nx)]
    write(case + '/0/U', 'FoamFile { version 2.0; format ascii; class volVectorField; object U; }\n'
          + 'dimensions [0 1 -1 0 0 0 0]; internalField nonuniform List<vector> %d (%s);\n'
          % (len(values), ' '.join(values))
          + 'boundaryField { %s walls { type slip; } }\n'
          % (endValues or 'inlet { type fixedValue; value uniform (%r 0 0); } '
             'outlet { type zeroGradient; }' % U))
    write(case + '/0/p_rgh', 'FoamFile { version 2.0; format ascii; class volScalarField; object p_rgh; }\n'
          + 'dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;\n'
          + 'boundaryField { %s walls { type zeroGradient; } }\n'
          % (endValues or 'inlet { type zeroGradient; } outlet { type fixedValue; value uniform 0; }'))
    k, d = int(p['k']), p['d']
    lines = ['# x y z vx vy vz wx wy wz radius: %d^3 spheres of d = %g m per bed cell' % (k, d)]
    s = h / k
    for i in range(int(p['bed0']), int(p['bed1'])):
        for j in range(ny):
            for l in range(nz):
                for a in range(k):
                    for b in range(k):
                        for c in range(k):
                            lines.append('%.9g %.9g %.9g 0 0 0 0 0 0 %.9g'
                                         % (i * h + (a + 0.5) * s, j * h + (b + 0.5) * s,
                                            l * h + (c + 0.5) * s, 0.5 * d))
    write(case + '/constant/bed.particles', '\n'.join(lines) + '\n')
    subStep = dt / int(p['subSteps'])
    write(case + '/constant/cloudProperties', HEADER % 'cloudProperties' + f'''
cloudName demCloud; coupling {p['coupling']}; dragSource {p['drag']}; interpolation cell;
voidFractionCoeffs {{ distribution centre; }}  // a fixed lattice bed: exact per cell
particleMotion {p['motion']}; manualInjection "constant/bed.particles";
explicitCouplingLimit {p['limit']};
timeStep {subStep!r}; injectionStartTime 0; checkInterval {int(p['checkInterval'])};
contactModel {{ normalTangential hertzMindlin; rolling none; }}
particle {{ density {p['density']}; shearModulus 1e7; poissonsRatio 0.3; }}
wall {{ shearModulus 7.93e10; poissonsRatio 0.3; }}
particleParticle {{ restitution 0.4; slidingFriction 0.3; rollingFriction 0.005; }}
particleWall {{ restitution 0.4; slidingFriction 0.3; rollingFriction 0.005; }}
injection {{ patch {'walls' if periodic else 'inlet'}; massFlowRate 0; velocity (0 0 0); seed 1;
    sizeDistribution {{ type fixed; diameter {d}; }} }}
outlets ({'' if periodic else 'outlet'});
''')
    # The case's own numbers, for the driver
    n = k ** 3 / h ** 3
    write(case + '/bedParameters', ''.join('%s %s\n' % kv for kv in p.items())
          + 'particlesPerVolume %r\nsolidsFraction %r\n' % (n, n * math.pi * d ** 3 / 6))


if __name__ == '__main__':
    main(sys.argv)
