#!/bin/sh
# The wind figure: for the moderate Dryden and the gust scenarios, the wind at the centre of mass (top) and the
# roll error of PD, PD + AFC (paper form) and PD + AFC (torque form) (bottom), each run 15 s, translation locked.
# Usage: scripts/wind_figure.sh [XQUAD] [OUT.png]   (defaults: build/xquad, docs/figures/wind.png)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
xquad=${1:-$root/build/xquad}
out=${2:-$root/docs/figures/wind.png}
work=${TMPDIR:-/tmp}/xquad_wind_figure.$$
trap 'rm -rf "$work"' EXIT
for s in dryden_moderate gust; do
  "$xquad" run "$root/scenarios/wind/$s.yaml" --out "$work/${s}_pd" -q
  for form in paper torque; do
    "$xquad" run "$root/scenarios/wind/$s.yaml" --set controller.type=pd_afc --set controller.afc.form=$form \
      --out "$work/${s}_$form" -q
  done
done

gnuplot <<GP
set terminal pngcairo size 1200,760 noenhanced font 'Sans,10'
set output '$out'
set datafile separator ','
set multiplot layout 2,2 title 'Wind on the Tamami airframe (borrowed aerodynamics), 3 m/s mean toward +y, translation locked'
set grid
set xlabel 'time [s]'
set ylabel 'wind at the centre of mass [m/s]'
set key left top
set title 'moderate Dryden turbulence, 10 m altitude'
plot '$work/dryden_moderate_pd/timeseries.csv' every 10 using (column("t_s")):(column("wind_x_mps")) with lines lc rgb '#888888' title 'wind x', \
     '' every 10 using (column("t_s")):(column("wind_y_mps")) with lines lc rgb '#1f77b4' title 'wind y (mean direction)', \
     '' every 10 using (column("t_s")):(column("wind_z_mps")) with lines lc rgb '#2ca02c' title 'wind z'
set title '1-cosine gust of 3 m/s over 9 m, from 2 s'
plot '$work/gust_pd/timeseries.csv' every 10 using (column("t_s")):(column("wind_y_mps")) with lines lw 2 lc rgb '#1f77b4' title 'wind y'
set ylabel 'roll error [rad]'
set title 'roll error, moderate Dryden'
plot '$work/dryden_moderate_pd/timeseries.csv' every 10 using (column("t_s")):(-column("roll_rad")) with lines lc rgb '#d62728' title 'PD', \
     '$work/dryden_moderate_paper/timeseries.csv' every 10 using (column("t_s")):(-column("roll_rad")) with lines lc rgb '#ff7f0e' title 'PD+AFC paper (Csens 0.18)', \
     '$work/dryden_moderate_torque/timeseries.csv' every 10 using (column("t_s")):(-column("roll_rad")) with lines lc rgb '#9467bd' title 'PD+AFC torque (gain 1)'
set title 'roll error, gust'
plot '$work/gust_pd/timeseries.csv' every 10 using (column("t_s")):(-column("roll_rad")) with lines lc rgb '#d62728' title 'PD', \
     '$work/gust_paper/timeseries.csv' every 10 using (column("t_s")):(-column("roll_rad")) with lines lc rgb '#ff7f0e' title 'PD+AFC paper (Csens 0.18)', \
     '$work/gust_torque/timeseries.csv' every 10 using (column("t_s")):(-column("roll_rad")) with lines lc rgb '#9467bd' title 'PD+AFC torque (gain 1)'
unset multiplot
GP
echo "wrote $out"
