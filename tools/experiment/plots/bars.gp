# Bar chart of an experiment table: mean score out of 30 per case and policy,
# with 95% CI whiskers.
#   gnuplot -e "data='X.dat'; out='X.png'; label='Case B-D, default density, ...'; policies='da do baseline'" bars.gp
# The data file has a header, then one row per case: case, mean, ci, mean, ci, ...
# in the order of `policies`. Every policy has one colour in every chart.
set terminal pngcairo size 1100,560 font "sans,11" noenhanced
set output out

# One colour per policy (Okabe-Ito palette), the same in every chart; a policy
# not listed here is brown.
colour(p) = p eq "baseline" ? "#0072b2" : \
            p eq "do"       ? "#56b4e9" : \
            p eq "da"       ? "#e69f00" : \
            p eq "da+do"    ? "#009e73" : \
            p eq "mvp"      ? "#cc79a7" : \
            p eq "hold"     ? "#999999" : \
            p eq "random"   ? "#f0e442" : "#8c564b"
name(p) = p eq "baseline" ? "baseline (plain agent)" : \
          p eq "do" ? "DO" : p eq "da" ? "DA" : p eq "da+do" ? "DA+DO" : p eq "mvp" ? "MVP" : p

set title "Score out of 30 (mean, 95% CI)\n".label
set style data histograms
set style histogram errorbars gap 2 lw 1.2
set style fill solid 0.85 border rgb "#333333"
set boxwidth 0.9
set key outside right top
set yrange [0:31]
set xlabel "case"
set ylabel "aircraft exiting without loss of separation"
set grid ytics
set key autotitle columnhead
plot for [i=1:words(policies)] data using (column(2*i)):(column(2*i+1)):xtic(1) \
     title name(word(policies, i)) lc rgb colour(word(policies, i))
