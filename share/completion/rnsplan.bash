# Bash completion for rnsplan. Source it (or copy it to /etc/bash_completion.d/rnsplan).
_rnsplan() {
  local cur prev cmd
  cur=${COMP_WORDS[COMP_CWORD]}
  prev=${COMP_WORDS[COMP_CWORD-1]}
  cmd=${COMP_WORDS[1]}
  if [[ $COMP_CWORD -eq 1 ]]; then
    COMPREPLY=($(compgen -W "plan check inspect simulate regress identify control collisions plot replay --help --version" -- "$cur"))
    return
  fi
  case $prev in
    -o|--output|--junit|--bench-json|--record) COMPREPLY=($(compgen -f -- "$cur")); return ;;
    --sensor-noise) COMPREPLY=($(compgen -W "default" -- "$cur")); return ;;
    --seed|--time-limit|--dt|-j|--bench|--q|--step|--servo|--noise|--noise-seed|--unknown|--duration|--harmonics|--period|--evaluations|--samples|--always-fraction|--never-margin) return ;;
  esac
  local opts
  case $cmd in
    plan) opts="-o --output --seed --time-limit --dt -q --quiet --help" ;;
    check) opts="--help" ;;
    inspect) opts="--q --frames --json --strict --help" ;;
    simulate) opts="--json --step --servo --record --noise --sensor-noise --noise-seed --help" ;;
    identify) opts="--unknown -o --output --json --design --duration --harmonics --period --evaluations --seed --help" ;;
    regress) opts="-j --junit --bench --bench-json -o --help" ;;
    control) opts="-o --output --quiet --help" ;;
    collisions) opts="-o --output --samples --always-fraction --never-margin --seed --help" ;;
    plot|replay) opts="--help" ;;
  esac
  if [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "$opts" -- "$cur"))
  elif [[ $cmd == inspect || $cmd == collisions ]]; then
    COMPREPLY=($(compgen -f -X '!*.@(urdf|json)' -- "$cur") $(compgen -d -- "$cur"))
  elif [[ ($cmd == plot || $cmd == replay) && $COMP_CWORD -ge 3 ]]; then
    COMPREPLY=($(compgen -d -- "$cur"))
  elif [[ ($cmd == simulate || $cmd == identify) && $COMP_CWORD -ge 3 ]]; then
    COMPREPLY=($(compgen -f -X '!*.csv' -- "$cur") $(compgen -d -- "$cur"))
  else
    COMPREPLY=($(compgen -f -X '!*.json' -- "$cur") $(compgen -d -- "$cur"))
  fi
}
complete -o filenames -F _rnsplan rnsplan
