# The flux model against the MD: window flux per sphere and compartment temperature vs N.
# Data: beyond_flux_model.csv (run index as in the report's table).
set terminal pngcairo size 1200,1250 font 'Sans,11'
set output 'beyond_flux_model.png'
set datafile separator ','
set grid
set key outside right top
set xlabel 'spheres in the compartment N'
set multiplot layout 3,1
set yrange [1e-7:1e-1]
set ylabel 'light flux per sphere and window'
set logscale y
set format y '10^{%L}'
plot 'beyond_flux_model.csv' skip 1 using (column(1) == 0 ? $2 : NaN):6:7 with yerrorbars pt 7 ps 0.8 lc rgb 'black' title "MD v' = 0.6 (ASY)" noenhanced, \
     '' skip 1 using (column(1) == 0 ? $2 : NaN):12 with lines lw 2 lc rgb 'black' title 'flux model (Eq. 2 with Eq. 3)', \
     '' skip 1 using (column(1) == 0 ? $2 : NaN):15 with lines lw 1.5 dt 2 lc rgb 'black' title 'Eq. 2 at the MD temperature', \
     'beyond_flux_model.csv' skip 1 using (column(1) == 1 ? $2 : NaN):6:7 with yerrorbars pt 7 ps 0.8 lc rgb 'red' title "MD v' = 0.8 (HOM)" noenhanced, \
     '' skip 1 using (column(1) == 1 ? $2 : NaN):12 with lines lw 2 lc rgb 'red' title '', \
     '' skip 1 using (column(1) == 1 ? $2 : NaN):15 with lines lw 1.5 dt 2 lc rgb 'red' title '', \
     'beyond_flux_model.csv' skip 1 using (column(1) == 2 ? $2 : NaN):6:7 with yerrorbars pt 7 ps 0.8 lc rgb 'blue' title "MD v' = 0.65 (OSC)" noenhanced, \
     '' skip 1 using (column(1) == 2 ? $2 : NaN):12 with lines lw 2 lc rgb 'blue' title '', \
     '' skip 1 using (column(1) == 2 ? $2 : NaN):15 with lines lw 1.5 dt 2 lc rgb 'blue' title ''
set ylabel 'heavy flux per sphere and window'
set logscale y
set format y '10^{%L}'
plot 'beyond_flux_model.csv' skip 1 using (column(1) == 0 ? $2 : NaN):8:9 with yerrorbars pt 7 ps 0.8 lc rgb 'black' title "MD v' = 0.6 (ASY)" noenhanced, \
     '' skip 1 using (column(1) == 0 ? $2 : NaN):13 with lines lw 2 lc rgb 'black' title 'flux model (Eq. 2 with Eq. 3)', \
     '' skip 1 using (column(1) == 0 ? $2 : NaN):16 with lines lw 1.5 dt 2 lc rgb 'black' title 'Eq. 2 at the MD temperature', \
     'beyond_flux_model.csv' skip 1 using (column(1) == 1 ? $2 : NaN):8:9 with yerrorbars pt 7 ps 0.8 lc rgb 'red' title "MD v' = 0.8 (HOM)" noenhanced, \
     '' skip 1 using (column(1) == 1 ? $2 : NaN):13 with lines lw 2 lc rgb 'red' title '', \
     '' skip 1 using (column(1) == 1 ? $2 : NaN):16 with lines lw 1.5 dt 2 lc rgb 'red' title '', \
     'beyond_flux_model.csv' skip 1 using (column(1) == 2 ? $2 : NaN):8:9 with yerrorbars pt 7 ps 0.8 lc rgb 'blue' title "MD v' = 0.65 (OSC)" noenhanced, \
     '' skip 1 using (column(1) == 2 ? $2 : NaN):13 with lines lw 2 lc rgb 'blue' title '', \
     '' skip 1 using (column(1) == 2 ? $2 : NaN):16 with lines lw 1.5 dt 2 lc rgb 'blue' title ''
set autoscale y
set ylabel 'temperature T'
unset logscale y
set format y '%g'
plot 'beyond_flux_model.csv' skip 1 using (column(1) == 0 ? $2 : NaN):10:11 with yerrorbars pt 7 ps 0.8 lc rgb 'black' title "MD v' = 0.6 (ASY)" noenhanced, \
     '' skip 1 using (column(1) == 0 ? $2 : NaN):14 with lines lw 2 lc rgb 'black' title 'flux model (Eq. 2 with Eq. 3)', \
     'beyond_flux_model.csv' skip 1 using (column(1) == 1 ? $2 : NaN):10:11 with yerrorbars pt 7 ps 0.8 lc rgb 'red' title "MD v' = 0.8 (HOM)" noenhanced, \
     '' skip 1 using (column(1) == 1 ? $2 : NaN):14 with lines lw 2 lc rgb 'red' title '', \
     'beyond_flux_model.csv' skip 1 using (column(1) == 2 ? $2 : NaN):10:11 with yerrorbars pt 7 ps 0.8 lc rgb 'blue' title "MD v' = 0.65 (OSC)" noenhanced, \
     '' skip 1 using (column(1) == 2 ? $2 : NaN):14 with lines lw 2 lc rgb 'blue' title ''
unset multiplot

unset output
set terminal svg size 1200,1250 font 'Sans,11' background rgb 'white'
set output 'beyond_flux_model.svg'
set datafile separator ','
set grid
set key outside right top
set xlabel 'spheres in the compartment N'
set multiplot layout 3,1
set yrange [1e-7:1e-1]
set ylabel 'light flux per sphere and window'
set logscale y
set format y '10^{%L}'
plot 'beyond_flux_model.csv' skip 1 using (column(1) == 0 ? $2 : NaN):6:7 with yerrorbars pt 7 ps 0.8 lc rgb 'black' title "MD v' = 0.6 (ASY)" noenhanced, \
     '' skip 1 using (column(1) == 0 ? $2 : NaN):12 with lines lw 2 lc rgb 'black' title 'flux model (Eq. 2 with Eq. 3)', \
     '' skip 1 using (column(1) == 0 ? $2 : NaN):15 with lines lw 1.5 dt 2 lc rgb 'black' title 'Eq. 2 at the MD temperature', \
     'beyond_flux_model.csv' skip 1 using (column(1) == 1 ? $2 : NaN):6:7 with yerrorbars pt 7 ps 0.8 lc rgb 'red' title "MD v' = 0.8 (HOM)" noenhanced, \
     '' skip 1 using (column(1) == 1 ? $2 : NaN):12 with lines lw 2 lc rgb 'red' title '', \
     '' skip 1 using (column(1) == 1 ? $2 : NaN):15 with lines lw 1.5 dt 2 lc rgb 'red' title '', \
     'beyond_flux_model.csv' skip 1 using (column(1) == 2 ? $2 : NaN):6:7 with yerrorbars pt 7 ps 0.8 lc rgb 'blue' title "MD v' = 0.65 (OSC)" noenhanced, \
     '' skip 1 using (column(1) == 2 ? $2 : NaN):12 with lines lw 2 lc rgb 'blue' title '', \
     '' skip 1 using (column(1) == 2 ? $2 : NaN):15 with lines lw 1.5 dt 2 lc rgb 'blue' title ''
set ylabel 'heavy flux per sphere and window'
set logscale y
set format y '10^{%L}'
plot 'beyond_flux_model.csv' skip 1 using (column(1) == 0 ? $2 : NaN):8:9 with yerrorbars pt 7 ps 0.8 lc rgb 'black' title "MD v' = 0.6 (ASY)" noenhanced, \
     '' skip 1 using (column(1) == 0 ? $2 : NaN):13 with lines lw 2 lc rgb 'black' title 'flux model (Eq. 2 with Eq. 3)', \
     '' skip 1 using (column(1) == 0 ? $2 : NaN):16 with lines lw 1.5 dt 2 lc rgb 'black' title 'Eq. 2 at the MD temperature', \
     'beyond_flux_model.csv' skip 1 using (column(1) == 1 ? $2 : NaN):8:9 with yerrorbars pt 7 ps 0.8 lc rgb 'red' title "MD v' = 0.8 (HOM)" noenhanced, \
     '' skip 1 using (column(1) == 1 ? $2 : NaN):13 with lines lw 2 lc rgb 'red' title '', \
     '' skip 1 using (column(1) == 1 ? $2 : NaN):16 with lines lw 1.5 dt 2 lc rgb 'red' title '', \
     'beyond_flux_model.csv' skip 1 using (column(1) == 2 ? $2 : NaN):8:9 with yerrorbars pt 7 ps 0.8 lc rgb 'blue' title "MD v' = 0.65 (OSC)" noenhanced, \
     '' skip 1 using (column(1) == 2 ? $2 : NaN):13 with lines lw 2 lc rgb 'blue' title '', \
     '' skip 1 using (column(1) == 2 ? $2 : NaN):16 with lines lw 1.5 dt 2 lc rgb 'blue' title ''
set autoscale y
set ylabel 'temperature T'
unset logscale y
set format y '%g'
plot 'beyond_flux_model.csv' skip 1 using (column(1) == 0 ? $2 : NaN):10:11 with yerrorbars pt 7 ps 0.8 lc rgb 'black' title "MD v' = 0.6 (ASY)" noenhanced, \
     '' skip 1 using (column(1) == 0 ? $2 : NaN):14 with lines lw 2 lc rgb 'black' title 'flux model (Eq. 2 with Eq. 3)', \
     'beyond_flux_model.csv' skip 1 using (column(1) == 1 ? $2 : NaN):10:11 with yerrorbars pt 7 ps 0.8 lc rgb 'red' title "MD v' = 0.8 (HOM)" noenhanced, \
     '' skip 1 using (column(1) == 1 ? $2 : NaN):14 with lines lw 2 lc rgb 'red' title '', \
     'beyond_flux_model.csv' skip 1 using (column(1) == 2 ? $2 : NaN):10:11 with yerrorbars pt 7 ps 0.8 lc rgb 'blue' title "MD v' = 0.65 (OSC)" noenhanced, \
     '' skip 1 using (column(1) == 2 ? $2 : NaN):14 with lines lw 2 lc rgb 'blue' title ''
unset multiplot

