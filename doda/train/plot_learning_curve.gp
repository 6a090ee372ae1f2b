# Learning curve of a training run: gnuplot -e "dir='runs/train'" plot_learning_curve.gp
# Reads dir/learning_curve.csv and, for the title, dir/train_config.json.
set datafile separator ","
set terminal pngcairo size 1200,800 font "sans,10" noenhanced
set output dir."/learning_curve.png"

# The title in words from the run's configuration: "case_a" -> "case A".
cfg(key) = system("grep -o '\"".key."\": *[^,}]*' '".dir."/train_config.json' 2>/dev/null | head -1 | sed 's/^[^:]*: *//; s/\"//g; s/^case_\\(.\\)$/case \\U\\1/'")
scenario = cfg("scenario")
what = strlen(scenario) > 0 ? \
       sprintf("%s, %s density, seed %s, %s episodes", scenario, cfg("density"), cfg("seed"), cfg("episodes")) : dir
set multiplot layout 2,1 title "D2MAV-A PPO training: ".what

# Both panels keep the same margins, so their episode axes line up, and the
# legends sit to the right of the data.
set lmargin at screen 0.07
set rmargin at screen 0.80
set key outside right top vertical Left reverse

set xlabel "episode"
set ylabel "score (aircraft exiting without LoS, of 30)"
set yrange [0:30.5]
set grid
plot dir."/learning_curve.csv" every ::1 using 1:3 with points pt 7 ps 0.3 lc rgb "#9fb7d9" title "episode", \
     "" every ::1 using 1:6 with lines lw 2 lc rgb "#1f4e9c" title "rolling mean"
unset yrange
set ylabel "loss terms"
set y2label "entropy"
set ytics nomirror
set y2tics
plot dir."/learning_curve.csv" every ::1 using 1:8 with lines lc rgb "#c0392b" title "policy loss", \
     "" every ::1 using 1:($9*100) with lines lc rgb "#27ae60" title "value loss x100", \
     "" every ::1 using 1:10 axes x1y2 with lines lc rgb "#7f8c8d" title "entropy"
unset multiplot
