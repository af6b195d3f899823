set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1a-no-safe.svg'
set title "(a) sources M11-M13 differ from M0 in gamma: no-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-a-M11-gamma-d-0-01-no-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-a-M12-gamma-d-0-03-no-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-a-M13-gamma-d-0-1-no-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-a-M11-gamma-d-0-01-no-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 4.5 dashtype 1 title "M11 (gamma, d=0.01) no-safe, Delta=0.8923", \
  'plot-a-M12-gamma-d-0-03-no-safe.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 3 dashtype 1 title "M12 (gamma, d=0.03) no-safe, Delta=2.265", \
  'plot-a-M13-gamma-d-0-1-no-safe.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 1.5 dashtype 1 title "M13 (gamma, d=0.1) no-safe, Delta=4.908", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1a-mnbe-safe.svg'
set title "(a) sources M11-M13 differ from M0 in gamma: mnbe-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-a-M11-gamma-d-0-01-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-a-M12-gamma-d-0-03-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-a-M13-gamma-d-0-1-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-a-M11-gamma-d-0-01-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 4.5 dashtype 1 title "M11 (gamma, d=0.01) mnbe-safe, Delta=0.8923", \
  'plot-a-M12-gamma-d-0-03-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 3 dashtype 1 title "M12 (gamma, d=0.03) mnbe-safe, Delta=2.265", \
  'plot-a-M13-gamma-d-0-1-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 1.5 dashtype 1 title "M13 (gamma, d=0.1) mnbe-safe, Delta=4.908", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1a-oracle-safe.svg'
set title "(a) sources M11-M13 differ from M0 in gamma: oracle-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-a-M11-gamma-d-0-01-oracle-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-a-M12-gamma-d-0-03-oracle-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-a-M13-gamma-d-0-1-oracle-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-a-M11-gamma-d-0-01-oracle-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 4.5 dashtype 1 title "M11 (gamma, d=0.01) oracle-safe, Delta=0.8923", \
  'plot-a-M12-gamma-d-0-03-oracle-safe.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 3 dashtype 1 title "M12 (gamma, d=0.03) oracle-safe, Delta=2.265", \
  'plot-a-M13-gamma-d-0-1-oracle-safe.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 1.5 dashtype 1 title "M13 (gamma, d=0.1) oracle-safe, Delta=4.908", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1a-sampled-mnbe-safe.svg'
set title "(a) sources M11-M13 differ from M0 in gamma: sampled-mnbe-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-a-M11-gamma-d-0-01-sampled-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-a-M12-gamma-d-0-03-sampled-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-a-M13-gamma-d-0-1-sampled-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-a-M11-gamma-d-0-01-sampled-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 4.5 dashtype 1 title "M11 (gamma, d=0.01) sampled-mnbe-safe, Delta=0.8923", \
  'plot-a-M12-gamma-d-0-03-sampled-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 3 dashtype 1 title "M12 (gamma, d=0.03) sampled-mnbe-safe, Delta=2.265", \
  'plot-a-M13-gamma-d-0-1-sampled-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 1.5 dashtype 1 title "M13 (gamma, d=0.1) sampled-mnbe-safe, Delta=4.908", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1a-q-from-source.svg'
set title "(a) sources M11-M13 differ from M0 in gamma: q-from-source (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-a-M11-gamma-d-0-01-Q-learning-from-Q-source.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-a-M12-gamma-d-0-03-Q-learning-from-Q-source.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-a-M13-gamma-d-0-1-Q-learning-from-Q-source.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-a-M11-gamma-d-0-01-Q-learning-from-Q-source.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 4.5 dashtype 2 title "M11 (gamma, d=0.01) Q-learning from Q_source, Delta=0.8923", \
  'plot-a-M12-gamma-d-0-03-Q-learning-from-Q-source.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 3 dashtype 2 title "M12 (gamma, d=0.03) Q-learning from Q_source, Delta=2.265", \
  'plot-a-M13-gamma-d-0-1-Q-learning-from-Q-source.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 1.5 dashtype 2 title "M13 (gamma, d=0.1) Q-learning from Q_source, Delta=4.908", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1b-no-safe.svg'
set title "(b) sources M21-M23 differ from M0 in r: no-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-b-M21-r-d-0-01-no-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-b-M22-r-d-0-05-no-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-b-M23-r-d-0-2-no-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-b-M21-r-d-0-01-no-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 4.5 dashtype 1 title "M21 (r, d=0.01) no-safe, Delta=0.0182", \
  'plot-b-M22-r-d-0-05-no-safe.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 3 dashtype 1 title "M22 (r, d=0.05) no-safe, Delta=0.1261", \
  'plot-b-M23-r-d-0-2-no-safe.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 1.5 dashtype 1 title "M23 (r, d=0.2) no-safe, Delta=0.3721", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1b-mnbe-safe.svg'
set title "(b) sources M21-M23 differ from M0 in r: mnbe-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-b-M21-r-d-0-01-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-b-M22-r-d-0-05-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-b-M23-r-d-0-2-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-b-M21-r-d-0-01-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 4.5 dashtype 1 title "M21 (r, d=0.01) mnbe-safe, Delta=0.0182", \
  'plot-b-M22-r-d-0-05-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 3 dashtype 1 title "M22 (r, d=0.05) mnbe-safe, Delta=0.1261", \
  'plot-b-M23-r-d-0-2-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 1.5 dashtype 1 title "M23 (r, d=0.2) mnbe-safe, Delta=0.3721", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1b-oracle-safe.svg'
set title "(b) sources M21-M23 differ from M0 in r: oracle-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-b-M21-r-d-0-01-oracle-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-b-M22-r-d-0-05-oracle-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-b-M23-r-d-0-2-oracle-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-b-M21-r-d-0-01-oracle-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 4.5 dashtype 1 title "M21 (r, d=0.01) oracle-safe, Delta=0.0182", \
  'plot-b-M22-r-d-0-05-oracle-safe.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 3 dashtype 1 title "M22 (r, d=0.05) oracle-safe, Delta=0.1261", \
  'plot-b-M23-r-d-0-2-oracle-safe.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 1.5 dashtype 1 title "M23 (r, d=0.2) oracle-safe, Delta=0.3721", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1b-sampled-mnbe-safe.svg'
set title "(b) sources M21-M23 differ from M0 in r: sampled-mnbe-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-b-M21-r-d-0-01-sampled-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-b-M22-r-d-0-05-sampled-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-b-M23-r-d-0-2-sampled-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-b-M21-r-d-0-01-sampled-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 4.5 dashtype 1 title "M21 (r, d=0.01) sampled-mnbe-safe, Delta=0.0182", \
  'plot-b-M22-r-d-0-05-sampled-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 3 dashtype 1 title "M22 (r, d=0.05) sampled-mnbe-safe, Delta=0.1261", \
  'plot-b-M23-r-d-0-2-sampled-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 1.5 dashtype 1 title "M23 (r, d=0.2) sampled-mnbe-safe, Delta=0.3721", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1b-q-from-source.svg'
set title "(b) sources M21-M23 differ from M0 in r: q-from-source (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-b-M21-r-d-0-01-Q-learning-from-Q-source.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-b-M22-r-d-0-05-Q-learning-from-Q-source.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-b-M23-r-d-0-2-Q-learning-from-Q-source.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-b-M21-r-d-0-01-Q-learning-from-Q-source.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 4.5 dashtype 2 title "M21 (r, d=0.01) Q-learning from Q_source, Delta=0.0182", \
  'plot-b-M22-r-d-0-05-Q-learning-from-Q-source.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 3 dashtype 2 title "M22 (r, d=0.05) Q-learning from Q_source, Delta=0.1261", \
  'plot-b-M23-r-d-0-2-Q-learning-from-Q-source.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 1.5 dashtype 2 title "M23 (r, d=0.2) Q-learning from Q_source, Delta=0.3721", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1c-no-safe.svg'
set title "(c) sources M31-M33 differ from M0 in P: no-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-c-M31-P-d-0-1-no-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-c-M32-P-d-0-3-no-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-c-M33-P-d-0-6-no-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-c-M31-P-d-0-1-no-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 4.5 dashtype 1 title "M31 (P, d=0.1) no-safe, Delta=0.001097", \
  'plot-c-M32-P-d-0-3-no-safe.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 3 dashtype 1 title "M32 (P, d=0.3) no-safe, Delta=0.003274", \
  'plot-c-M33-P-d-0-6-no-safe.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 1.5 dashtype 1 title "M33 (P, d=0.6) no-safe, Delta=0.005958", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1c-mnbe-safe.svg'
set title "(c) sources M31-M33 differ from M0 in P: mnbe-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-c-M31-P-d-0-1-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-c-M32-P-d-0-3-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-c-M33-P-d-0-6-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-c-M31-P-d-0-1-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 4.5 dashtype 1 title "M31 (P, d=0.1) mnbe-safe, Delta=0.001097", \
  'plot-c-M32-P-d-0-3-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 3 dashtype 1 title "M32 (P, d=0.3) mnbe-safe, Delta=0.003274", \
  'plot-c-M33-P-d-0-6-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 1.5 dashtype 1 title "M33 (P, d=0.6) mnbe-safe, Delta=0.005958", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1c-oracle-safe.svg'
set title "(c) sources M31-M33 differ from M0 in P: oracle-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-c-M31-P-d-0-1-oracle-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-c-M32-P-d-0-3-oracle-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-c-M33-P-d-0-6-oracle-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-c-M31-P-d-0-1-oracle-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 4.5 dashtype 1 title "M31 (P, d=0.1) oracle-safe, Delta=0.001097", \
  'plot-c-M32-P-d-0-3-oracle-safe.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 3 dashtype 1 title "M32 (P, d=0.3) oracle-safe, Delta=0.003274", \
  'plot-c-M33-P-d-0-6-oracle-safe.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 1.5 dashtype 1 title "M33 (P, d=0.6) oracle-safe, Delta=0.005958", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1c-sampled-mnbe-safe.svg'
set title "(c) sources M31-M33 differ from M0 in P: sampled-mnbe-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-c-M31-P-d-0-1-sampled-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-c-M32-P-d-0-3-sampled-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-c-M33-P-d-0-6-sampled-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-c-M31-P-d-0-1-sampled-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 4.5 dashtype 1 title "M31 (P, d=0.1) sampled-mnbe-safe, Delta=0.001097", \
  'plot-c-M32-P-d-0-3-sampled-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 3 dashtype 1 title "M32 (P, d=0.3) sampled-mnbe-safe, Delta=0.003274", \
  'plot-c-M33-P-d-0-6-sampled-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 1.5 dashtype 1 title "M33 (P, d=0.6) sampled-mnbe-safe, Delta=0.005958", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1c-q-from-source.svg'
set title "(c) sources M31-M33 differ from M0 in P: q-from-source (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-c-M31-P-d-0-1-Q-learning-from-Q-source.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-c-M32-P-d-0-3-Q-learning-from-Q-source.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-c-M33-P-d-0-6-Q-learning-from-Q-source.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-c-M31-P-d-0-1-Q-learning-from-Q-source.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 4.5 dashtype 2 title "M31 (P, d=0.1) Q-learning from Q_source, Delta=0.001097", \
  'plot-c-M32-P-d-0-3-Q-learning-from-Q-source.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 3 dashtype 2 title "M32 (P, d=0.3) Q-learning from Q_source, Delta=0.003274", \
  'plot-c-M33-P-d-0-6-Q-learning-from-Q-source.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 1.5 dashtype 2 title "M33 (P, d=0.6) Q-learning from Q_source, Delta=0.005958", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1d-no-safe.svg'
set title "(d) source M4 (all components, d = 0.02): no-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-d-M4-all-d-0-02-no-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-d-M4-all-d-0-02-no-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 1.5 dashtype 1 title "M4 (all, d=0.02) no-safe, Delta=1.652", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1d-mnbe-safe.svg'
set title "(d) source M4 (all components, d = 0.02): mnbe-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-d-M4-all-d-0-02-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-d-M4-all-d-0-02-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 1.5 dashtype 1 title "M4 (all, d=0.02) mnbe-safe, Delta=1.652", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1d-oracle-safe.svg'
set title "(d) source M4 (all components, d = 0.02): oracle-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-d-M4-all-d-0-02-oracle-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-d-M4-all-d-0-02-oracle-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 1.5 dashtype 1 title "M4 (all, d=0.02) oracle-safe, Delta=1.652", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1d-sampled-mnbe-safe.svg'
set title "(d) source M4 (all components, d = 0.02): sampled-mnbe-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-d-M4-all-d-0-02-sampled-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-d-M4-all-d-0-02-sampled-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 1.5 dashtype 1 title "M4 (all, d=0.02) sampled-mnbe-safe, Delta=1.652", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1d-q-from-source.svg'
set title "(d) source M4 (all components, d = 0.02): q-from-source (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-d-M4-all-d-0-02-Q-learning-from-Q-source.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-d-M4-all-d-0-02-Q-learning-from-Q-source.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 1.5 dashtype 2 title "M4 (all, d=0.02) Q-learning from Q_source, Delta=1.652", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1d.svg'
set title "(d) source M4 (all components, d = 0.02): every rule (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-d-M4-all-d-0-02-no-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-d-M4-all-d-0-02-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-d-M4-all-d-0-02-oracle-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-d-M4-all-d-0-02-sampled-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#e7298a' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-d-M4-all-d-0-02-Q-learning-from-Q-source.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#66a61e' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-d-M4-all-d-0-02-no-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 7.5 dashtype 1 title "M4 (all, d=0.02) no-safe, Delta=1.652", \
  'plot-d-M4-all-d-0-02-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 6 dashtype 1 title "M4 (all, d=0.02) mnbe-safe, Delta=1.652", \
  'plot-d-M4-all-d-0-02-oracle-safe.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 4.5 dashtype 1 title "M4 (all, d=0.02) oracle-safe, Delta=1.652", \
  'plot-d-M4-all-d-0-02-sampled-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#e7298a' pointtype 7 pointinterval 37 pointsize 1.2 linewidth 3 dashtype 1 title "M4 (all, d=0.02) sampled-mnbe-safe, Delta=1.652", \
  'plot-d-M4-all-d-0-02-Q-learning-from-Q-source.dat' using 1:2 with linespoints linecolor rgb '#66a61e' pointtype 8 pointinterval 43 pointsize 1.2 linewidth 1.5 dashtype 2 title "M4 (all, d=0.02) Q-learning from Q_source, Delta=1.652", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1e-no-safe.svg'
set title "(e) source M5 (all components, d = 0.1): no-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-e-M5-all-d-0-1-no-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-e-M5-all-d-0-1-no-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 1.5 dashtype 1 title "M5 (all, d=0.1) no-safe, Delta=4.95", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1e-mnbe-safe.svg'
set title "(e) source M5 (all components, d = 0.1): mnbe-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-e-M5-all-d-0-1-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-e-M5-all-d-0-1-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 1.5 dashtype 1 title "M5 (all, d=0.1) mnbe-safe, Delta=4.95", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1e-oracle-safe.svg'
set title "(e) source M5 (all components, d = 0.1): oracle-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-e-M5-all-d-0-1-oracle-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-e-M5-all-d-0-1-oracle-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 1.5 dashtype 1 title "M5 (all, d=0.1) oracle-safe, Delta=4.95", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1e-sampled-mnbe-safe.svg'
set title "(e) source M5 (all components, d = 0.1): sampled-mnbe-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-e-M5-all-d-0-1-sampled-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-e-M5-all-d-0-1-sampled-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 1.5 dashtype 1 title "M5 (all, d=0.1) sampled-mnbe-safe, Delta=4.95", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1e-q-from-source.svg'
set title "(e) source M5 (all components, d = 0.1): q-from-source (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-e-M5-all-d-0-1-Q-learning-from-Q-source.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-e-M5-all-d-0-1-Q-learning-from-Q-source.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 1.5 dashtype 2 title "M5 (all, d=0.1) Q-learning from Q_source, Delta=4.95", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1e.svg'
set title "(e) source M5 (all components, d = 0.1): every rule (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-e-M5-all-d-0-1-no-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-e-M5-all-d-0-1-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-e-M5-all-d-0-1-oracle-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-e-M5-all-d-0-1-sampled-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#e7298a' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-e-M5-all-d-0-1-Q-learning-from-Q-source.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#66a61e' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-e-M5-all-d-0-1-no-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 7.5 dashtype 1 title "M5 (all, d=0.1) no-safe, Delta=4.95", \
  'plot-e-M5-all-d-0-1-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 6 dashtype 1 title "M5 (all, d=0.1) mnbe-safe, Delta=4.95", \
  'plot-e-M5-all-d-0-1-oracle-safe.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 4.5 dashtype 1 title "M5 (all, d=0.1) oracle-safe, Delta=4.95", \
  'plot-e-M5-all-d-0-1-sampled-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#e7298a' pointtype 7 pointinterval 37 pointsize 1.2 linewidth 3 dashtype 1 title "M5 (all, d=0.1) sampled-mnbe-safe, Delta=4.95", \
  'plot-e-M5-all-d-0-1-Q-learning-from-Q-source.dat' using 1:2 with linespoints linecolor rgb '#66a61e' pointtype 8 pointinterval 43 pointsize 1.2 linewidth 1.5 dashtype 2 title "M5 (all, d=0.1) Q-learning from Q_source, Delta=4.95", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1f-no-safe.svg'
set title "(f) source M6 (all components, d = 0.3): no-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-f-M6-all-d-0-3-no-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-f-M6-all-d-0-3-no-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 1.5 dashtype 1 title "M6 (all, d=0.3) no-safe, Delta=7.639", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1f-mnbe-safe.svg'
set title "(f) source M6 (all components, d = 0.3): mnbe-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-f-M6-all-d-0-3-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-f-M6-all-d-0-3-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 1.5 dashtype 1 title "M6 (all, d=0.3) mnbe-safe, Delta=7.639", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1f-oracle-safe.svg'
set title "(f) source M6 (all components, d = 0.3): oracle-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-f-M6-all-d-0-3-oracle-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-f-M6-all-d-0-3-oracle-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 1.5 dashtype 1 title "M6 (all, d=0.3) oracle-safe, Delta=7.639", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1f-sampled-mnbe-safe.svg'
set title "(f) source M6 (all components, d = 0.3): sampled-mnbe-safe (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-f-M6-all-d-0-3-sampled-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-f-M6-all-d-0-3-sampled-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 1.5 dashtype 1 title "M6 (all, d=0.3) sampled-mnbe-safe, Delta=7.639", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1f-q-from-source.svg'
set title "(f) source M6 (all components, d = 0.3): q-from-source (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-f-M6-all-d-0-3-Q-learning-from-Q-source.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-f-M6-all-d-0-3-Q-learning-from-Q-source.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 1.5 dashtype 2 title "M6 (all, d=0.3) Q-learning from Q_source, Delta=7.639", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'fig1f.svg'
set title "(f) source M6 (all components, d = 0.3): every rule (one run, no band)" noenhanced
set logscale xy
set xlabel 'step n'
set ylabel 'E_n = max |Q_n - Q*| (certified upper bound)' noenhanced
set key bottom left opaque box noenhanced
set grid
set xrange [1:10000]
plot 'plot-f-M6-all-d-0-3-no-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#1b9e77' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-f-M6-all-d-0-3-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#d95f02' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-f-M6-all-d-0-3-oracle-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#7570b3' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-f-M6-all-d-0-3-sampled-mnbe-safe.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#e7298a' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-f-M6-all-d-0-3-Q-learning-from-Q-source.dat' using 1:($3>0?$3:1/0):4 with filledcurves fillcolor rgb '#66a61e' fillstyle transparent solid 0.2 noborder notitle, \
  'plot-f-M6-all-d-0-3-no-safe.dat' using 1:2 with linespoints linecolor rgb '#1b9e77' pointtype 4 pointinterval 19 pointsize 1.2 linewidth 7.5 dashtype 1 title "M6 (all, d=0.3) no-safe, Delta=7.639", \
  'plot-f-M6-all-d-0-3-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#d95f02' pointtype 5 pointinterval 25 pointsize 1.2 linewidth 6 dashtype 1 title "M6 (all, d=0.3) mnbe-safe, Delta=7.639", \
  'plot-f-M6-all-d-0-3-oracle-safe.dat' using 1:2 with linespoints linecolor rgb '#7570b3' pointtype 6 pointinterval 31 pointsize 1.2 linewidth 4.5 dashtype 1 title "M6 (all, d=0.3) oracle-safe, Delta=7.639", \
  'plot-f-M6-all-d-0-3-sampled-mnbe-safe.dat' using 1:2 with linespoints linecolor rgb '#e7298a' pointtype 7 pointinterval 37 pointsize 1.2 linewidth 3 dashtype 1 title "M6 (all, d=0.3) sampled-mnbe-safe, Delta=7.639", \
  'plot-f-M6-all-d-0-3-Q-learning-from-Q-source.dat' using 1:2 with linespoints linecolor rgb '#66a61e' pointtype 8 pointinterval 43 pointsize 1.2 linewidth 1.5 dashtype 2 title "M6 (all, d=0.3) Q-learning from Q_source, Delta=7.639", \
  'plot-Q-learning-rescaled-linear.dat' using 1:2 with lines dashtype 3 linewidth 2 linecolor 'grey40' title "Q-learning rescaled-linear", \
  'plot-Q-learning.dat' using 1:2 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning'
unset output
reset
set terminal svg size 900,560 dynamic font 'sans,12'
set output 'delta-sweep.svg'
set title "E_N at N = 10000 against Delta, every source (one run, no band)" noenhanced
set logscale xy
set xlabel 'Delta = MNE(Q_source)' noenhanced
set ylabel 'E_N (certified upper bound)' noenhanced
set key top left opaque box noenhanced
set grid
plot 'delta-sweep-mnbe-safe.dat' using 1:2:($3>0?$3:1/0):4 with yerrorbars linecolor rgb '#1b9e77' pointtype 4 pointsize 2.6 title "mnbe-safe", \
  'delta-sweep-no-safe.dat' using 1:2:($3>0?$3:1/0):4 with yerrorbars linecolor rgb '#d95f02' pointtype 6 pointsize 2.2 title "no-safe", \
  'delta-sweep-oracle-safe.dat' using 1:2:($3>0?$3:1/0):4 with yerrorbars linecolor rgb '#7570b3' pointtype 8 pointsize 1.8 title "oracle-safe", \
  'delta-sweep-q-from-source.dat' using 1:2:($3>0?$3:1/0):4 with yerrorbars linecolor rgb '#e7298a' pointtype 10 pointsize 1.4 title "q-from-source", \
  'delta-sweep-sampled-mnbe-safe.dat' using 1:2:($3>0?$3:1/0):4 with yerrorbars linecolor rgb '#66a61e' pointtype 12 pointsize 1 title "sampled-mnbe-safe", \
  3.6547741093370085 with lines dashtype 2 linewidth 4 linecolor 'black' title 'Q-learning E_N'
unset output
reset
