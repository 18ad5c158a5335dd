# Dwell-time distributions (empirical CDF of dwell / mean dwell) of the MD and the flux model.
# Data: order_dwell_times.csv.
set terminal pngcairo size 900,560 font 'Sans,11'
set output 'order_dwell_times.png'
set datafile separator ','
set grid
set key right bottom
set xrange [0:4]
set yrange [0:1.05]
set xlabel 'dwell time / mean dwell time'
set ylabel 'fraction of dwells shorter'
set samples 400
plot 'order_dwell_times.csv' skip 1 using (strcol(1) eq "MD (oscillating runs)" ? $3 : NaN):4 with steps lw 2 lc rgb 'red' title "MD (oscillating runs) (207 dwells, mean 14053)" noenhanced, \
     'order_dwell_times.csv' skip 1 using (strcol(1) eq "flux model with noise" ? $3 : NaN):4 with steps lw 2 lc rgb 'blue' title "flux model with noise (106 dwells, mean 7941)" noenhanced, \
     'order_dwell_times.csv' skip 1 using (strcol(1) eq "deterministic flux model" ? $3 : NaN):4 with steps lw 2 lc rgb 'black' title "deterministic flux model (17 dwells, mean 10179)" noenhanced, \
     1 - exp(-x) lw 1.5 dt 2 lc rgb 'gray40' title 'memoryless: 1 - exp(-x)'

unset output
set terminal svg size 900,560 font 'Sans,11' background rgb 'white'
set output 'order_dwell_times.svg'
set datafile separator ','
set grid
set key right bottom
set xrange [0:4]
set yrange [0:1.05]
set xlabel 'dwell time / mean dwell time'
set ylabel 'fraction of dwells shorter'
set samples 400
plot 'order_dwell_times.csv' skip 1 using (strcol(1) eq "MD (oscillating runs)" ? $3 : NaN):4 with steps lw 2 lc rgb 'red' title "MD (oscillating runs) (207 dwells, mean 14053)" noenhanced, \
     'order_dwell_times.csv' skip 1 using (strcol(1) eq "flux model with noise" ? $3 : NaN):4 with steps lw 2 lc rgb 'blue' title "flux model with noise (106 dwells, mean 7941)" noenhanced, \
     'order_dwell_times.csv' skip 1 using (strcol(1) eq "deterministic flux model" ? $3 : NaN):4 with steps lw 2 lc rgb 'black' title "deterministic flux model (17 dwells, mean 10179)" noenhanced, \
     1 - exp(-x) lw 1.5 dt 2 lc rgb 'gray40' title 'memoryless: 1 - exp(-x)'

