# A name whose line break would end a gnuplot comment and run the next line (system "…").
name: "injected\nsystem \"touch /tmp/trady_pwned\""
