#!/bin/sh
# Resolution study of the 1D detonation cases (docs/validation.md "TNT slab 1D", "TNT-water
# tube 1D"): runs uwx at 1000, 2000, 4000, 8000 TNT particles and prints the front speed, the
# peak pressure against CJ, the interface pressure and the energy drift.
# usage: tools/tnt_1d_study.sh UWX OUTDIR [N ...]
set -e
UWX=$1; OUT=$2; shift 2
NS=${*:-1000 2000 4000 8000}
SRC=$(cd "$(dirname "$0")/.." && pwd)
for n in $NS; do
  dx=$(/usr/bin/python3 -c "print(0.1/$n)")
  "$UWX" "$SRC/inputs/tnt_slab_1d.yaml" -o "$OUT/slab_$n" --overwrite --quiet \
    --set particles.spacing=$dx --set output.interval=1e-7 > /dev/null
  printf "slab  N = %5d: " "$n"
  /usr/bin/python3 "$SRC/tools/plot_tnt_1d.py" front "$OUT/slab_$n/tnt_slab_1d.xmf"
  /usr/bin/python3 -c "import numpy as np; d=np.loadtxt('$OUT/slab_$n/energy.csv',delimiter=',',comments='#',skiprows=1); print('              max |energy drift| %.2e' % abs(d[:,5]).max())"
  "$UWX" "$SRC/inputs/tnt_water_1d.yaml" -o "$OUT/water_$n" --overwrite --quiet \
    --set particles.spacing=$dx --set time.end=16e-6 --set output.interval=5e-8 > /dev/null
  printf "water N = %5d: " "$n"
  /usr/bin/python3 "$SRC/tools/plot_tnt_1d.py" interface "$OUT/water_$n/tnt_water_1d.xmf"
  /usr/bin/python3 -c "import numpy as np; d=np.loadtxt('$OUT/water_$n/energy.csv',delimiter=',',comments='#',skiprows=1); print('              max |energy drift| %.2e' % abs(d[:,5]).max())"
done
