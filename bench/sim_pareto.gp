# Pareto chart of bench_sim_pareto's CSV: CPU time against error, one series per method.
# gnuplot -e "in='pareto.csv'; out='pareto.png'" bench/sim_pareto.gp
set datafile separator ','
set terminal pngcairo size 1200,520 font ',10'
set output out
set multiplot layout 1,2 title 'Speed against error (reference: implicit Euler, 16x smaller step, CG 1e-9)'
set logscale xy
set grid
set key bottom left
set xlabel 'CPU time for the run (s)'
set ylabel 'vertex RMS distance to reference at frame 15 (mm)'
plot in using (strcol(1) eq 'implicit-euler' ? $7 : 1/0):($8 > 0 ? $8 : 1/0) with points pt 7 ps 1.5 title 'implicit Euler (substeps, CG cap)', \
     in using (strcol(1) eq 'xpbd' ? $7 : 1/0):($8 > 0 ? $8 : 1/0) with points pt 5 ps 1.5 title 'XPBD (substeps, sweeps)', \
     in using (strcol(1) eq 'reference' ? $7 : 1/0):(0.01) with points pt 9 ps 2 title 'reference (time; error 0)'
set ylabel 'mean |strain - reference strain| at the end'
plot in using (strcol(1) eq 'implicit-euler' ? $7 : 1/0):($12 > 0 ? $12 : 1/0) with points pt 7 ps 1.5 title 'implicit Euler', \
     in using (strcol(1) eq 'xpbd' ? $7 : 1/0):($12 > 0 ? $12 : 1/0) with points pt 5 ps 1.5 title 'XPBD'
unset multiplot
