# Fig. 1(d), second panel: the mean cluster lifetime of the MD (censored exponential estimate over
# all replicas' cluster episodes, docs/MODEL.md 6.4).
# Data: fig1d_lifetimes.csv.
set terminal pngcairo size 900,640 font 'Sans,11'
set output 'fig1d_lifetimes.png'
set datafile separator ','
set grid
set xrange [0.45:1.05]
set yrange [0.03:0.67]
set xlabel "driving velocity v'"
set ylabel 'heavy fraction {/Symbol F}_h'
set title "MD: mean cluster lifetime over all replicas" noenhanced
set key outside below center horizontal
set bmargin 7
set logscale cb
set format cb '%g'
set cblabel 'mean cluster lifetime (units of sqrt(r/g))' noenhanced
set palette defined (0 '#fde725', 1 '#21918c', 2 '#440154')
plot 'fig1d_lifetimes.csv' skip 1 using ($10 == $10 ? $1 : NaN):2:10 with points pt 5 ps 3 lc palette title 'lifetime', \
     'fig1d_lifetimes.csv' skip 1 using ($9 == 1 ? $1 : NaN):2 with points pt 8 ps 2.5 lw 2 lc rgb 'black' title 'exceeds the run: no change seen', \
     'fig1d_lifetimes.csv' skip 1 using ($11 == 1 && $9 == 0 ? $1 : NaN):2 with points pt 6 ps 2.5 lw 2 lc rgb 'black' title 'no cluster ended: colour is a lower bound', \
     'fig1d_lifetimes.csv' skip 1 using ($6 + $7 == 0 ? $1 : NaN):2 with points pt 2 ps 2 lw 2 lc rgb 'gray50' title 'no cluster'

unset output
set terminal svg size 900,640 font 'Sans,11' background rgb 'white'
set output 'fig1d_lifetimes.svg'
set datafile separator ','
set grid
set xrange [0.45:1.05]
set yrange [0.03:0.67]
set xlabel "driving velocity v'"
set ylabel 'heavy fraction {/Symbol F}_h'
set title "MD: mean cluster lifetime over all replicas" noenhanced
set key outside below center horizontal
set bmargin 7
set logscale cb
set format cb '%g'
set cblabel 'mean cluster lifetime (units of sqrt(r/g))' noenhanced
set palette defined (0 '#fde725', 1 '#21918c', 2 '#440154')
plot 'fig1d_lifetimes.csv' skip 1 using ($10 == $10 ? $1 : NaN):2:10 with points pt 5 ps 3 lc palette title 'lifetime', \
     'fig1d_lifetimes.csv' skip 1 using ($9 == 1 ? $1 : NaN):2 with points pt 8 ps 2.5 lw 2 lc rgb 'black' title 'exceeds the run: no change seen', \
     'fig1d_lifetimes.csv' skip 1 using ($11 == 1 && $9 == 0 ? $1 : NaN):2 with points pt 6 ps 2.5 lw 2 lc rgb 'black' title 'no cluster ended: colour is a lower bound', \
     'fig1d_lifetimes.csv' skip 1 using ($6 + $7 == 0 ? $1 : NaN):2 with points pt 2 ps 2 lw 2 lc rgb 'gray50' title 'no cluster'

