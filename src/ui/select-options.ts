// The options of a <select>, replaced as a whole: the pattern menu, the settings panel's menus and
// the export sizes all list (value, label) pairs.

export interface SelectOption {
  readonly value: string;
  readonly label: string;
}

export function fillOptions(select: HTMLSelectElement, options: readonly SelectOption[]): void {
  select.replaceChildren(
    ...options.map(({ value, label }) => {
      const option = document.createElement('option');
      option.value = value;
      option.textContent = label;
      return option;
    }),
  );
}
