"""The last touches every tutorial plot shares: labels, legend, layout, PNG."""


def finish(fig, ax, png, xlabel, ylabel, title):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=120)


def finish_panels(fig, axes, png, xlabel, ylabel, title):
    """A row of panels sharing y: x labels on each, the y label and legend on the first."""
    for ax in axes:
        ax.set_xlabel(xlabel)
    axes[0].set_ylabel(ylabel)
    axes[0].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
