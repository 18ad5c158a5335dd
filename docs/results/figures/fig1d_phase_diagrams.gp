# Fig. 1(d): MD phase diagram (left) and the deterministic flux model's (right), same axes.
# Data: fig1d_phase_diagrams.csv (model, v', phi_h, state).
set terminal pngcairo size 1400,660 font 'Sans,11'
set output 'fig1d_phase_diagrams.png'
set datafile separator ','
set grid
set xrange [0.25:1.55]
set yrange [0.03:0.67]
set xlabel "driving velocity v'"
set ylabel 'heavy fraction {/Symbol F}_h'
set key outside below center horizontal maxrows 2 samplen 1 spacing 1.2 width 1
set bmargin 9
set multiplot layout 1,2
set title "MD: 231 of 231 runs, t = 100000" noenhanced
plot 'fig1d_phase_diagrams_md_pies.csv' skip 1 using (strcol(6) eq 'ASY' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'black' title 'ASY', \
     'fig1d_phase_diagrams_md_pies.csv' skip 1 using (strcol(6) eq 'HOM' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'forest-green' title 'HOM', \
     'fig1d_phase_diagrams_md_pies.csv' skip 1 using (strcol(6) eq 'OSC' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'red' title 'OSC', \
     'fig1d_phase_diagrams_md_pies.csv' skip 1 using (strcol(6) eq 'd-OSC' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'dark-violet' title 'd-OSC', \
     'fig1d_phase_diagrams_md_pies.csv' skip 1 using (strcol(6) eq 'SLOW' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'dark-orange' title 'SLOW', \
     'fig1d_phase_diagrams_md_pies.csv' skip 1 using (strcol(6) eq 'undecided' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'gray50' title 'undecided'
set title "flux model (deterministic), v' step 0.025" noenhanced
plot 'fig1d_phase_diagrams.csv' skip 1 using (strcol(1) eq 'stability' && strcol(4) eq 'clustering' ? $2 : NaN):3 with points pt 5 ps 3.6 lc rgb '#d9d9d9' title 'unstable: clustering', \
     'fig1d_phase_diagrams.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'ASY' ? $2 : NaN):3 with points pt 5 ps 1.8 lc rgb 'black' title 'ASY', \
     'fig1d_phase_diagrams.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'HOM' ? $2 : NaN):3 with points pt 7 ps 1.9 lc rgb 'forest-green' title 'HOM', \
     'fig1d_phase_diagrams.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'OSC' ? $2 : NaN):3 with points pt 9 ps 2.3 lc rgb 'red' title 'OSC', \
     'fig1d_phase_diagrams.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'd-OSC' ? $2 : NaN):3 with points pt 11 ps 2.3 lc rgb 'dark-violet' title 'd-OSC', \
     'fig1d_phase_diagrams.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'SLOW' ? $2 : NaN):3 with points pt 13 ps 2.1 lc rgb 'dark-orange' title 'SLOW'
unset multiplot

unset output
set terminal svg size 1400,660 font 'Sans,11' background rgb 'white'
set output 'fig1d_phase_diagrams.svg'
set datafile separator ','
set grid
set xrange [0.25:1.55]
set yrange [0.03:0.67]
set xlabel "driving velocity v'"
set ylabel 'heavy fraction {/Symbol F}_h'
set key outside below center horizontal maxrows 2 samplen 1 spacing 1.2 width 1
set bmargin 9
set multiplot layout 1,2
set title "MD: 231 of 231 runs, t = 100000" noenhanced
plot 'fig1d_phase_diagrams_md_pies.csv' skip 1 using (strcol(6) eq 'ASY' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'black' title 'ASY', \
     'fig1d_phase_diagrams_md_pies.csv' skip 1 using (strcol(6) eq 'HOM' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'forest-green' title 'HOM', \
     'fig1d_phase_diagrams_md_pies.csv' skip 1 using (strcol(6) eq 'OSC' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'red' title 'OSC', \
     'fig1d_phase_diagrams_md_pies.csv' skip 1 using (strcol(6) eq 'd-OSC' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'dark-violet' title 'd-OSC', \
     'fig1d_phase_diagrams_md_pies.csv' skip 1 using (strcol(6) eq 'SLOW' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'dark-orange' title 'SLOW', \
     'fig1d_phase_diagrams_md_pies.csv' skip 1 using (strcol(6) eq 'undecided' ? $1 : NaN):2:3:4:5 with circles fs solid 1.0 border rgb 'white' lc rgb 'gray50' title 'undecided'
set title "flux model (deterministic), v' step 0.025" noenhanced
plot 'fig1d_phase_diagrams.csv' skip 1 using (strcol(1) eq 'stability' && strcol(4) eq 'clustering' ? $2 : NaN):3 with points pt 5 ps 3.6 lc rgb '#d9d9d9' title 'unstable: clustering', \
     'fig1d_phase_diagrams.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'ASY' ? $2 : NaN):3 with points pt 5 ps 1.8 lc rgb 'black' title 'ASY', \
     'fig1d_phase_diagrams.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'HOM' ? $2 : NaN):3 with points pt 7 ps 1.9 lc rgb 'forest-green' title 'HOM', \
     'fig1d_phase_diagrams.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'OSC' ? $2 : NaN):3 with points pt 9 ps 2.3 lc rgb 'red' title 'OSC', \
     'fig1d_phase_diagrams.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'd-OSC' ? $2 : NaN):3 with points pt 11 ps 2.3 lc rgb 'dark-violet' title 'd-OSC', \
     'fig1d_phase_diagrams.csv' skip 1 using (strcol(1) eq 'flux' && strcol(4) eq 'SLOW' ? $2 : NaN):3 with points pt 13 ps 2.1 lc rgb 'dark-orange' title 'SLOW'
unset multiplot

