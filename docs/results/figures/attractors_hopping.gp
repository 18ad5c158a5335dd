# Hopping between the flux model's cycles against K. Data: attractors_hopping.csv.
set terminal pngcairo size 1100,460 font 'Sans,11'
set output 'attractors_hopping.png'
set datafile separator ','
set multiplot layout 1,2
set grid
set key top left
set xlabel 'noise K'
set ylabel 'reversal fraction'
set yrange [0:1]
set offsets 0.2, 0.2, 0, 0
set object 1 rect from graph 0, first 0.3877320448236999 to graph 1, first 0.5221528511247854 fc rgb 'gray85' fs solid 0.6 noborder behind
set arrow 1 from graph 0, first 0.45410628019323673 to graph 1, first 0.45410628019323673 nohead lc rgb 'black' dt 2
set label 1 'MD: 94/207' at graph 0.02, first 0.45410628019323673 offset 0,0.7
plot 'attractors_hopping.csv' skip 1 using 1:4:5:6 with yerrorbars pt 7 lc rgb 'blue' title 'noisy flux model (95 %)', \
     0.5 lc rgb 'gray40' dt 3 title 'random direction'
unset object 1
unset arrow 1
unset label 1
set yrange [*:*]
set logscale y
set ylabel 'mean residence on one cycle'
plot 'attractors_hopping.csv' skip 1 using 1:7:8:9 with yerrorbars pt 7 lc rgb 'red' title 'censored exponential MLE (95 %)'
unset multiplot

unset output
set terminal svg size 1100,460 font 'Sans,11' background rgb 'white'
set output 'attractors_hopping.svg'
set datafile separator ','
set multiplot layout 1,2
set grid
set key top left
set xlabel 'noise K'
set ylabel 'reversal fraction'
set yrange [0:1]
set offsets 0.2, 0.2, 0, 0
set object 1 rect from graph 0, first 0.3877320448236999 to graph 1, first 0.5221528511247854 fc rgb 'gray85' fs solid 0.6 noborder behind
set arrow 1 from graph 0, first 0.45410628019323673 to graph 1, first 0.45410628019323673 nohead lc rgb 'black' dt 2
set label 1 'MD: 94/207' at graph 0.02, first 0.45410628019323673 offset 0,0.7
plot 'attractors_hopping.csv' skip 1 using 1:4:5:6 with yerrorbars pt 7 lc rgb 'blue' title 'noisy flux model (95 %)', \
     0.5 lc rgb 'gray40' dt 3 title 'random direction'
unset object 1
unset arrow 1
unset label 1
set yrange [*:*]
set logscale y
set ylabel 'mean residence on one cycle'
plot 'attractors_hopping.csv' skip 1 using 1:7:8:9 with yerrorbars pt 7 lc rgb 'red' title 'censored exponential MLE (95 %)'
unset multiplot

