# Bar chart of an experiment table: mean score out of 30 per case and policy
# with 95% CI whiskers. gnuplot -e "data='X.dat'; out='X.png'; label='...'; n=4" bars.gp
# (n = number of policies: the file has a header, then case, mean, ci, mean, ci, ...)
set terminal pngcairo size 1100,560 font "sans,11" noenhanced
set output out
set title "Score out of 30 (mean, 95% CI) - ".label
set style data histograms
set style histogram errorbars gap 2 lw 1.2
set style fill solid 0.85 border rgb "#333333"
set boxwidth 0.9
set key outside right top
set yrange [0:31]
set ylabel "aircraft exiting without loss of separation"
set grid ytics
set key autotitle columnhead
plot for [i=1:n] data using (column(2*i)):(column(2*i+1)):xtic(1) title columnhead(2*i)
