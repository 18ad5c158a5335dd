# Fig. 1(d): MD phase diagram (left) and the deterministic flux model's (right), same axes.
# Data: measured_flux_phase_diagram.csv (model, v', phi_h, state).
set terminal pngcairo size 1400,660 font 'Sans,11'
set output 'measured_flux_phase_diagram.png'
set datafile separator ','
set grid
set xrange [0.45:1.05]
set yrange [0.03:0.67]
set xlabel "driving velocity v'"
set ylabel 'heavy fraction {/Symbol F}_h'
set key outside below center horizontal maxrows 2 samplen 1 spacing 1.2 width 1
set bmargin 9
set multiplot layout 1,2
set title "MD (majority of its replicas)" noenhanced
plot 'measured_flux_phase_diagram_md_pies.csv' skip 1 using (strcol(6) eq 'ASY' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'black' title 'ASY', \
     'measured_flux_phase_diagram_md_pies.csv' skip 1 using (strcol(6) eq 'HOM' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'forest-green' title 'HOM', \
     'measured_flux_phase_diagram_md_pies.csv' skip 1 using (strcol(6) eq 'OSC' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'red' title 'OSC', \
     'measured_flux_phase_diagram_md_pies.csv' skip 1 using (strcol(6) eq 'd-OSC' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'dark-violet' title 'd-OSC', \
     'measured_flux_phase_diagram_md_pies.csv' skip 1 using (strcol(6) eq 'SLOW' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'dark-orange' title 'SLOW', \
     'measured_flux_phase_diagram_md_pies.csv' skip 1 using (strcol(6) eq 'undecided' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'gray50' title 'undecided'
set title "flux model with the measured fluxes, v' step 0.0125" noenhanced
plot 'measured_flux_phase_diagram.csv' skip 1 using (strcol(1) eq 'stability' && strcol(4) eq 'clustering' ? $2 : NaN):3 with points pt 5 ps 3.6 lc rgb '#d9d9d9' title 'unstable: clustering', \
     'measured_flux_phase_diagram.csv' skip 1 using (strcol(1) eq 'stability' && strcol(4) eq 'oscillation' ? $2 : NaN):3 with points pt 5 ps 3.6 lc rgb '#ffd8a8' title 'unstable: oscillation', \
     'measured_flux_phase_diagram.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'ASY' ? $2 : NaN):3 with points pt 5 ps 1.8 lc rgb 'black' title 'ASY', \
     'measured_flux_phase_diagram.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'HOM' ? $2 : NaN):3 with points pt 7 ps 1.9 lc rgb 'forest-green' title 'HOM', \
     'measured_flux_phase_diagram.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'OSC' ? $2 : NaN):3 with points pt 9 ps 2.3 lc rgb 'red' title 'OSC', \
     'measured_flux_phase_diagram.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'd-OSC' ? $2 : NaN):3 with points pt 11 ps 2.3 lc rgb 'dark-violet' title 'd-OSC', \
     'measured_flux_phase_diagram.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'SLOW' ? $2 : NaN):3 with points pt 13 ps 2.1 lc rgb 'dark-orange' title 'SLOW', \
     'measured_flux_phase_diagram.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'undecided' ? $2 : NaN):3 with points pt 6 ps 1.8 lc rgb 'gray50' title 'undecided'
unset multiplot

unset output
set terminal svg size 1400,660 font 'Sans,11' background rgb 'white'
set output 'measured_flux_phase_diagram.svg'
set datafile separator ','
set grid
set xrange [0.45:1.05]
set yrange [0.03:0.67]
set xlabel "driving velocity v'"
set ylabel 'heavy fraction {/Symbol F}_h'
set key outside below center horizontal maxrows 2 samplen 1 spacing 1.2 width 1
set bmargin 9
set multiplot layout 1,2
set title "MD (majority of its replicas)" noenhanced
plot 'measured_flux_phase_diagram_md_pies.csv' skip 1 using (strcol(6) eq 'ASY' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'black' title 'ASY', \
     'measured_flux_phase_diagram_md_pies.csv' skip 1 using (strcol(6) eq 'HOM' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'forest-green' title 'HOM', \
     'measured_flux_phase_diagram_md_pies.csv' skip 1 using (strcol(6) eq 'OSC' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'red' title 'OSC', \
     'measured_flux_phase_diagram_md_pies.csv' skip 1 using (strcol(6) eq 'd-OSC' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'dark-violet' title 'd-OSC', \
     'measured_flux_phase_diagram_md_pies.csv' skip 1 using (strcol(6) eq 'SLOW' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'dark-orange' title 'SLOW', \
     'measured_flux_phase_diagram_md_pies.csv' skip 1 using (strcol(6) eq 'undecided' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'gray50' title 'undecided'
set title "flux model with the measured fluxes, v' step 0.0125" noenhanced
plot 'measured_flux_phase_diagram.csv' skip 1 using (strcol(1) eq 'stability' && strcol(4) eq 'clustering' ? $2 : NaN):3 with points pt 5 ps 3.6 lc rgb '#d9d9d9' title 'unstable: clustering', \
     'measured_flux_phase_diagram.csv' skip 1 using (strcol(1) eq 'stability' && strcol(4) eq 'oscillation' ? $2 : NaN):3 with points pt 5 ps 3.6 lc rgb '#ffd8a8' title 'unstable: oscillation', \
     'measured_flux_phase_diagram.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'ASY' ? $2 : NaN):3 with points pt 5 ps 1.8 lc rgb 'black' title 'ASY', \
     'measured_flux_phase_diagram.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'HOM' ? $2 : NaN):3 with points pt 7 ps 1.9 lc rgb 'forest-green' title 'HOM', \
     'measured_flux_phase_diagram.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'OSC' ? $2 : NaN):3 with points pt 9 ps 2.3 lc rgb 'red' title 'OSC', \
     'measured_flux_phase_diagram.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'd-OSC' ? $2 : NaN):3 with points pt 11 ps 2.3 lc rgb 'dark-violet' title 'd-OSC', \
     'measured_flux_phase_diagram.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'SLOW' ? $2 : NaN):3 with points pt 13 ps 2.1 lc rgb 'dark-orange' title 'SLOW', \
     'measured_flux_phase_diagram.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'undecided' ? $2 : NaN):3 with points pt 6 ps 1.8 lc rgb 'gray50' title 'undecided'
unset multiplot

